// Loads the torch module next to the executable and runs a command in it.
#include <dlfcn.h>

#include <string>

#include "cli/output.h"
#include "cli/torch_args.h"
#include "motiongen/mocap/error.h"

namespace motiongen::cli {

namespace {

std::string module_path() {
  const std::string exe = executable_path();
  const std::size_t slash = exe.rfind('/');
  return (slash == std::string::npos ? std::string(".") : exe.substr(0, slash)) + "/libmotiongen_torch_commands.so";
}

}  // namespace

int run_torch_command(const std::string& name, const nlohmann::json& args) {
#if !MOTIONGEN_WITH_GENERATOR
  throw Error(
      "this motiongen was built without the generator (MOTIONGEN_WITH_GENERATOR=OFF), which this command needs");
#endif
  const std::string path = module_path();
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw Error(std::string("cannot load the generator module: ") + ::dlerror(), path);
  using Fn = int (*)(const char*, const char*);
  auto fn = reinterpret_cast<Fn>(::dlsym(handle, "motiongen_torch_command"));
  if (!fn) throw Error("the generator module has no entry point", path);
  const std::string json = args.dump();
  return fn(name.c_str(), json.c_str());  // the module stays loaded until exit
}

}  // namespace motiongen::cli
