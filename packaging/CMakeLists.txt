# Install and package: `cmake --install build --prefix P` puts the programs in P/bin, the lessons
# (with their scenes) in P/share/shadestep/lessons - where an installed shadestep looks for them
# (ui/include/shadestep/ui/paths.hpp) - and the desktop entry and icon where desktops look.
# `cd build && cpack -G DEB` makes a .deb of the same tree under /usr.
include(GNUInstallDirs)

# The programs: app/CMakeLists.txt (install(TARGETS ...)). The lessons folder whole: the lessons,
# their README and scenes/.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/lessons/ DESTINATION ${CMAKE_INSTALL_DATADIR}/shadestep/lessons)
install(FILES shadestep.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES shadestep.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES shadestep.png DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/256x256/apps)

set(CPACK_PACKAGE_NAME shadestep)
set(CPACK_PACKAGE_VENDOR "shadestep")
set(CPACK_PACKAGE_CONTACT "shadestep maintainers <shadestep@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "see how a polygon's pixels get their colour: flat, Gouraud and Phong shading step by step")
set(CPACK_PACKAGE_DESCRIPTION "A step-through visualizer of the interpolation maths of surface rendering (the illumination
model, flat, Gouraud and Phong shading, Mach bands) as taught in ICMC-USP SCC0250, where every number shown is
what real OpenGL (Mesa llvmpipe) computes. shadestep-view is the window; shadestep the command line (render, trace,
compare against OpenGL, export lesson figures).")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
# Shared libraries (libOSMesa, libEGL, libOpenGL, libglfw, libGL, libstdc++...) from dpkg-shlibdeps;
# beside them what is loaded by name at run time: Mesa's EGL vendor and DRI drivers (llvmpipe) and
# the DejaVu fonts the UI opens from /usr/share/fonts.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(shadestep_runtime_depends "fonts-dejavu-core, libgl1-mesa-dri, libgl1")  # libgl1: GLFW dlopens libGL.so.1 for the window
if("egl" IN_LIST SHADESTEP_GL_BUILT)
  string(APPEND shadestep_runtime_depends ", libegl-mesa0")
endif()
set(CPACK_DEBIAN_PACKAGE_DEPENDS "${shadestep_runtime_depends}")
# The programs go in stripped (the build keeps its debug info: RelWithDebInfo's 45 MB programs hold
# about 2 MB of code each); a developer debugs from the build tree, not from the package.
set(CPACK_STRIP_FILES ON)
set(CPACK_GENERATOR DEB)
include(CPack)
