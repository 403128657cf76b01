# --- render: PNG filmstrips and animated GIFs of clips through libgd (Debian libgd-dev; mocap below it) ---
find_package(PkgConfig REQUIRED)
pkg_check_modules(GD REQUIRED IMPORTED_TARGET GLOBAL gdlib)
motiongen_library(motiongen_render SOURCES render.cpp PUBLIC motiongen_mocap PRIVATE PkgConfig::GD)
