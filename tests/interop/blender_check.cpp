// Checks a BVH that Blender exported (after importing motiongen's BVH)
// against motiongen's own BVH: same joints, same frame count, and the same
// world joint positions once Blender's Z-up axes are turned back to Y-up
// (the importer maps Y-up to Z-up: (x, y, z) -> (x, -z, y)).
//
// usage: blender_check OURS.bvh BLENDER.bvh REPORT.json
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "motiongen/mocap/bvh.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/fk.h"

using namespace motiongen;

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: blender_check OURS.bvh BLENDER.bvh REPORT.json\n");
    return 2;
  }
  try {
    const Clip ours = load_bvh(argv[1]);
    const Clip theirs = load_bvh(argv[2]);
    std::ifstream rf(argv[3]);
    const nlohmann::json report = nlohmann::json::parse(rf);
    int failures = 0;
    auto check = [&](bool ok, const std::string& what) {
      std::printf("%s %s\n", ok ? "ok  " : "FAIL", what.c_str());
      failures += ok ? 0 : 1;
    };
    const int joints = ours.skeleton()->bone_count();
    check(report["bones"].get<int>() == joints, "Blender imported " + std::to_string(report["bones"].get<int>()) +
                                                    " bones for " + std::to_string(joints) + " joints");
    check(report["frames"].get<int>() == ours.frames(), "Blender imported " +
                                                            std::to_string(report["frames"].get<int>()) +
                                                            " frames of " + std::to_string(ours.frames()));
    check(std::abs(report["fps"].get<double>() - ours.fps()) < 1e-6, "Blender scene rate matches the BVH Frame Time");
    check(theirs.skeleton()->bone_count() == joints,
          "motiongen reads Blender's BVH with " + std::to_string(theirs.skeleton()->bone_count()) + " joints");
    check(theirs.frames() == ours.frames(),
          "motiongen reads Blender's BVH with " + std::to_string(theirs.frames()) + " frames");
    check(std::abs(theirs.fps() - ours.fps()) < 1e-6,
          "Blender's Frame Time reads back as " + std::to_string(theirs.fps()) + " fps");
    if (failures == 0) {
      const JointPositions a = forward_kinematics(ours);
      const JointPositions b = forward_kinematics(theirs);
      double worst = 0;
      int missing = 0;
      for (int j = 0; j < joints; ++j) {
        const int k = theirs.skeleton()->find_bone(ours.skeleton()->bone(j).name);
        if (k < 0) {
          ++missing;
          continue;
        }
        for (int f = 0; f < ours.frames(); ++f) {
          const Vec3 p = a.at(f, j);
          const Vec3 q = b.at(f, k);
          worst = std::max(worst, norm(Vec3{p.x, -p.z, p.y} - q));
        }
      }
      check(missing == 0, std::to_string(missing) + " joints missing by name");
      char buf[128];
      std::snprintf(buf, sizeof buf, "joint positions agree within %.2e units (limit 2e-3)", worst);
      check(worst < 2e-3, buf);
    }
    return failures == 0 ? 0 : 1;
  } catch (const Error& e) {
    std::fprintf(stderr, "blender_check: error: %s\n", e.what());
    return 2;
  }
}
