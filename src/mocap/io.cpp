#include "motiongen/mocap/io.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "motiongen/mocap/error.h"

namespace motiongen {

std::string read_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Error("is a directory, not a file", path);
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw Error(std::string("cannot open: ") + std::strerror(errno), path);
  std::string data;
  char buf[1 << 16];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) data.append(buf, n);
  const bool bad = std::ferror(f);
  std::fclose(f);
  if (bad) throw Error("read error", path);
  return data;
}

namespace {

constexpr const char* kTemporaryMark = ".tmp-motiongen-";

// Makes the renames into `dir` durable (a crash after the call keeps them); best effort.
void sync_folder(const std::filesystem::path& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

bool is_temporary_file(const std::string& path) {
  return std::filesystem::path(path).filename().string().find(kTemporaryMark) != std::string::npos;
}

void write_files_atomic(const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<std::string> temps;
  auto cleanup = [&] {
    for (const std::string& t : temps) std::remove(t.c_str());
  };
  for (const auto& [path, content] : files) {
    const std::string tmp = path + kTemporaryMark + std::to_string(::getpid());
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) {
      const std::string why = std::strerror(errno);
      cleanup();
      throw Error("cannot write: " + why, path);
    }
    temps.push_back(tmp);
    const bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size() && std::fflush(f) == 0 &&
                    ::fsync(::fileno(f)) == 0;
    const bool closed = std::fclose(f) == 0;
    if (!ok || !closed) {
      cleanup();
      throw Error("cannot write (disk full?)", path);
    }
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (std::rename(temps[i].c_str(), files[i].first.c_str()) != 0) {
      const std::string why = std::strerror(errno);
      for (std::size_t j = i; j < temps.size(); ++j) std::remove(temps[j].c_str());
      throw Error("cannot rename into place: " + why, files[i].first);
    }
  }
  std::vector<std::filesystem::path> dirs;
  for (const auto& file : files) {
    const std::filesystem::path dir = std::filesystem::path(file.first).parent_path();
    if (std::find(dirs.begin(), dirs.end(), dir) == dirs.end()) dirs.push_back(dir);
  }
  for (const auto& dir : dirs) sync_folder(dir);
}

std::string extension_of(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

std::string replace_extension(const std::string& path, std::string_view ext) {
  std::filesystem::path p(path);
  p.replace_extension(std::string(".") + std::string(ext));
  return p.string();
}

}  // namespace motiongen
