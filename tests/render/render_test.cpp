// Pictures: which frames are drawn, and PNG / GIF files with the expected
// size and frame count (read back with libgd), drawn where the body is.
#include "motiongen/render/render.h"

#include <gd.h>
#include <gtest/gtest.h>

#include "mocap/small_files.h"
#include "motiongen/mocap/amc.h"
#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/error.h"

namespace motiongen::render {
namespace {

Clip small_clip(int frames) { return parse_amc(test::small_amc(frames, 0.5), parse_asf(test::small_asf())); }

TEST(Render, FramesDrawn) {
  RenderSettings s;
  EXPECT_EQ(frames_drawn(s, 100, 120, false), (std::vector<int>{0, 14, 28, 42, 56, 70, 84, 99}));
  EXPECT_EQ(frames_drawn(s, 10, 120, true).size(), 3u);  // every 4th frame at 120 fps: 30 per second
  s.first = 2, s.last = 8, s.step = 3;
  EXPECT_EQ(frames_drawn(s, 10, 120, false), (std::vector<int>{2, 5, 8}));
  s.last = 10;
  EXPECT_THROW(frames_drawn(s, 10, 120, false), Error);
  s.last = 1;
  EXPECT_THROW(s.validate(), Error);
}

TEST(Render, PngFilmstrip) {
  const Clip a = small_clip(20), b = small_clip(12);
  RenderSettings s;
  s.cell = 100;
  const std::string png = render_png({{"a", &a, ""}, {"b", &b, ""}}, s);
  ASSERT_EQ(png.compare(1, 3, "PNG"), 0);
  gdImagePtr im = gdImageCreateFromPngPtr(static_cast<int>(png.size()), const_cast<char*>(png.data()));
  ASSERT_NE(im, nullptr);
  EXPECT_EQ(gdImageSX(im), 8 * 100);
  EXPECT_EQ(gdImageSY(im), 2 * (100 + 16));
  // Something other than the background is drawn in the first cell's body area.
  int drawn = 0;
  for (int y = 40; y < 110; ++y)
    for (int x = 0; x < 100; ++x) drawn += gdImageGetPixel(im, x, y) != gdImageGetPixel(im, 0, gdImageSY(im) - 1);
  EXPECT_GT(drawn, 20);
  gdImageDestroy(im);
}

TEST(Render, AnimatedGif) {
  const Clip a = small_clip(40);
  RenderSettings s;
  s.cell = 64;
  s.step = 5;
  const std::string gif = render_gif({{"a", &a, ""}, {"a again", &a, ""}}, s);
  ASSERT_EQ(gif.compare(0, 6, "GIF89a"), 0);
  // One image descriptor (0x2c after a graphic control extension) per frame drawn.
  int frames = 0;
  for (std::size_t i = 0; i + 8 < gif.size(); ++i)
    if (static_cast<unsigned char>(gif[i]) == 0x21 && static_cast<unsigned char>(gif[i + 1]) == 0xf9 &&
        static_cast<unsigned char>(gif[i + 2]) == 4 && static_cast<unsigned char>(gif[i + 7]) == 0)
      ++frames;
  EXPECT_EQ(frames, 8);
  gdImagePtr im = gdImageCreateFromGifPtr(static_cast<int>(gif.size()), const_cast<char*>(gif.data()));
  ASSERT_NE(im, nullptr);
  EXPECT_EQ(gdImageSX(im), 2 * 64);
  gdImageDestroy(im);
  EXPECT_THROW(render_gif({}, s), Error);
}

}  // namespace
}  // namespace motiongen::render
