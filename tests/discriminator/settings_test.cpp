#include <gtest/gtest.h>

#include "motiongen/discriminator/settings.h"
#include "motiongen/mocap/error.h"

namespace motiongen::discriminator {
namespace {

TEST(Settings, Validate) {
  Settings s;
  s.window = 1;
  EXPECT_THROW(s.validate(), Error);
  s = Settings{};
  s.crucial_threshold = 1.5;
  EXPECT_THROW(s.validate(), Error);
  s = Settings{};
  s.templates_per_style = 0;
  EXPECT_THROW(s.validate(), Error);
  s = Settings{};
  s.short_crop = 1;
  EXPECT_THROW(s.validate(), Error);
  s.short_crop = -2;
  EXPECT_THROW(s.validate(), Error);
  s.short_crop = s.window;  // crops must be shorter than the window
  EXPECT_THROW(s.validate(), Error);
  EXPECT_NO_THROW(Settings{}.validate());
  EXPECT_EQ(parse_short_crop("auto"), Settings::kAutoShortCrop);
  EXPECT_EQ(parse_short_crop("0"), 0);
  EXPECT_EQ(parse_short_crop("96"), 96);
  for (const char* bad : {"1", "-1", "x", "", "96f", " 96"}) EXPECT_THROW(parse_short_crop(bad), Error) << bad;
}

TEST(Settings, ShortCropErrorsNameTheValueAsTheCallerKnowsIt) {
  try {
    parse_short_crop("1");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.reason(), "short crop must be auto, 0 or a frame count of at least 2 (got '1')");
  }
  try {
    parse_short_crop("often", "--short-crop");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.reason(), "--short-crop must be auto, 0 or a frame count of at least 2 (got 'often')");
  }
}

TEST(Settings, MethodAndRuleNames) {
  EXPECT_EQ(method_name(TemplateMethod::paper), "paper");
  EXPECT_EQ(method_name(TemplateMethod::dba), "dba");
  EXPECT_EQ(rule_name(Rule::paper), "paper");
  EXPECT_EQ(rule_name(Rule::calibrated), "calibrated");
  const Settings s;
  EXPECT_EQ(s.band().radius, s.band_radius);
  EXPECT_EQ(s.band().full, s.full_band);
}

}  // namespace
}  // namespace motiongen::discriminator
