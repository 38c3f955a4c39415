greenpack_add_test(test_render
  test_axes.cpp
  test_colour_maps.cpp
  test_culling.cpp
  test_gl_backends.cpp
  test_icosphere.cpp
  test_line_plot.cpp
  test_map_plot.cpp
  test_offscreen_context.cpp
  test_page.cpp
  test_png.cpp
  test_schematic.cpp
  test_sphere_scene.cpp
  LIBS greenpack_render PkgConfig::PLPLOT)
