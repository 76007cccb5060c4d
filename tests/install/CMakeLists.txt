# Install.InstalledShadestepExportsLessonOne and Install.DebInstallsWithoutDevPackages: the install tree and the
# .deb as a user gets them (packaging/CMakeLists.txt). They install or package the programs that
# are already built, so they run after the build, like every ctest; each works in a temporary folder.
add_test(NAME Install.InstalledShadestepExportsLessonOne
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh prefix ${PROJECT_BINARY_DIR})
add_test(NAME Install.DebInstallsWithoutDevPackages
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh deb ${PROJECT_BINARY_DIR})
# cpack and cmake --install both read the whole build tree's install rules; one at a time.
set_tests_properties(Install.InstalledShadestepExportsLessonOne Install.DebInstallsWithoutDevPackages PROPERTIES
                     TIMEOUT 300 RESOURCE_LOCK shadestep_install)
