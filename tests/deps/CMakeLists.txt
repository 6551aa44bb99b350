# Is scripts/deps.sh the whole truth? Every system file this build used (package
# configs, pkg-config modules, headers, linked libraries, found programs) must
# come from a package deps.sh lists or one that a listed package Depends on.
# Runs on the finished build tree; `ctest --preset ci -L deps` runs it alone.
add_test(NAME deps_cover_build
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check-deps.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(deps_cover_build PROPERTIES LABELS deps TIMEOUT 120 SKIP_RETURN_CODE 77)
