#include <gtest/gtest.h>

#include "motiongen/discriminator/discriminator.h"
#include "test_clips.h"

namespace motiongen::discriminator {
namespace {

// The packed path (one thread) against the pair batch (two threads) on real
// data with every joint crucial (59 DOF: four lane groups) and windows longer
// than some clips (template sets of different lengths): the same distances.
TEST_F(RealData, PackedTemplatesEqualThePairBatch) {
  MOTIONGEN_REQUIRE_DATA();
  const std::vector<TrainingClip> training = actor("bd");
  std::vector<const DatasetClip*> probes;
  for (const DatasetClip& c : *clips_)
    if (c.row->subject != "bd" && probes.size() < 6) probes.push_back(&c);
  Settings s;
  s.calibration_folds = 2;
  s.crucial_threshold = 1e-9;
  s.window = 400;
  s.stride = 200;
  const Model model = discriminator::train(training, {"squat", "hop", "rotate", "grab"}, s);
  ASSERT_EQ(model.crucial_channels.size(), model.channels.size());
  ASSERT_EQ(model.packed.sets, model.sets());
  std::size_t packed_sets = 0;
  for (const auto& g : model.packed.groups) {
    packed_sets += g.sets.size();
    EXPECT_EQ(g.blocks.size(), (g.sets.size() * model.channels.size() + dtw::kBlockLanes - 1) / dtw::kBlockLanes);
  }
  EXPECT_EQ(packed_sets, static_cast<std::size_t>(model.sets()));
  EXPECT_GE(model.packed.groups.size(), 2u)
      << "every template set has one length: the mixed-length path is not exercised";
  for (const DatasetClip* c : probes) {
    const Recognition one = recognize(model, c->clip, 1), two = recognize(model, c->clip, 2);
    EXPECT_EQ(one.style_distance, two.style_distance) << c->row->path;
    EXPECT_EQ(one.votes, two.votes) << c->row->path;
  }
}

// Two template sets of different lengths over two crucial channels.
Model two_set_model() {
  Model m;
  m.styles = {"a", "b"};
  m.channels = {"a.x", "b.x"};
  m.templates = {{1, 2, 3, 4, 5}, {5, 4, 3, 2, 1}, {0, 1, 0, 1, 0, 1, 0}, {1, 0, 1, 0, 1, 0, 1}};
  m.template_style = {0, 1};
  m.crucial_channels = {0, 1};
  return m;
}

TEST(PackedTemplates, GroupsByLengthAndNoticesEdits) {
  Model m = two_set_model();
  pack_templates(m);
  ASSERT_EQ(m.packed.groups.size(), 2u);
  EXPECT_EQ(m.packed.groups[0].length, 5);
  EXPECT_EQ(m.packed.groups[1].sets, (std::vector<int>{1}));
  EXPECT_EQ(m.packed.groups[0].blocks.size(), 1u);
  EXPECT_TRUE(packing_is_current(m.packed, m));
  m.templates[2].back() = 9;
  EXPECT_FALSE(packing_is_current(m.packed, m));
  m.templates[3].push_back(0);  // a set's templates of different lengths: no packing
  EXPECT_TRUE(packed_templates(m).empty());
  EXPECT_FALSE(packing_is_current(PackedTemplates{}, m));
}

}  // namespace
}  // namespace motiongen::discriminator
