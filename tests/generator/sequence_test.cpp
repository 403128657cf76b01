#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "generator/tiny_walk_fixture.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"
#include "support/test_data.h"

namespace motiongen::generator {
namespace {

// A writer killed before its rename leaves TARGET.tmp-motiongen-PID, cut
// short or whole: neither is a second model of the bank.
TEST_F(TinyWalk, BankSkipsTheTemporariesOfKilledWrites) {
  MOTIONGEN_REQUIRE_DATA();
  const Model m = train(*clips_, "walk", tiny());
  namespace fs = std::filesystem;
  const std::string dir = ::testing::TempDir() + "/bank-leftovers";
  fs::remove_all(dir);
  fs::create_directories(dir);
  m.save(dir + "/walk.gen");
  const std::string bytes = read_file(dir + "/walk.gen");
  write_file_atomic(dir + "/walk.gen.tmp-motiongen-99999", bytes.substr(0, bytes.size() / 2));
  write_file_atomic(dir + "/run.gen.tmp-motiongen-99998", bytes);
  const Bank bank = load_bank(dir);
  ASSERT_EQ(bank.models.size(), 1u);
  EXPECT_EQ(bank.files[0], dir + "/walk.gen");
  fs::remove(dir + "/walk.gen");
  EXPECT_THROW(load_bank(dir), Error);  // no model in the folder
  fs::remove_all(dir);
}

TEST_F(TinyWalk, BankSequenceAndRepair) {
  MOTIONGEN_REQUIRE_DATA();
  const Model m = train(*clips_, "walk", tiny());
  namespace fs = std::filesystem;
  const std::string dir = ::testing::TempDir() + "/bank";
  fs::remove_all(dir);
  fs::create_directories(dir);
  m.save(dir + "/a.gen");
  write_file_atomic(dir + "/notes.txt", "not a model");
  const Bank bank = load_bank(dir);
  ASSERT_EQ(bank.models.size(), 1u);
  ASSERT_NE(bank.find("walk"), nullptr);
  EXPECT_EQ(bank.find("run"), nullptr);
  EXPECT_EQ(bank.style_list(), "walk");
  m.save(dir + "/b.gen");
  try {
    load_bank(dir);
    ADD_FAILURE() << "two models of one style accepted";
  } catch (const Error& e) {
    EXPECT_NE(e.reason().find("a.gen"), std::string::npos) << e.what();
    EXPECT_NE(e.reason().find("b.gen"), std::string::npos) << e.what();
  }
  const Clip& clip = (*clips_)[0].clip;
  const Clip seq = generate_sequence(clip, {{&m, 50}, {&m, 30}});
  EXPECT_EQ(seq.frames(), clip.frames() + 80);
  EXPECT_EQ(std::vector<float>(seq.row(0), seq.row(clip.frames())), clip.data());

  // Repair touches only the missing bones inside the gap.
  const Clip fixed = repair(m, clip, {"lfemur"}, 100, 159);
  const int c0 = clip.skeleton()->bone(clip.skeleton()->find_bone("lfemur")).first_channel;
  int changed_outside = 0, changed_inside = 0;
  for (int f = 0; f < clip.frames(); ++f)
    for (int c = 0; c < clip.channels(); ++c) {
      const bool diff = fixed.at(f, c) != clip.at(f, c);
      const bool in_gap = f >= 100 && f <= 159 && c >= c0 && c < c0 + 3;
      (in_gap ? changed_inside : changed_outside) += diff ? 1 : 0;
    }
  EXPECT_EQ(changed_outside, 0);
  EXPECT_GT(changed_inside, 100);
  EXPECT_THROW(repair(m, clip, {"lfemur"}, 0, 10), Error);
  EXPECT_THROW(repair(m, clip, {"nobone"}, 5, 10), Error);
}

}  // namespace
}  // namespace motiongen::generator
