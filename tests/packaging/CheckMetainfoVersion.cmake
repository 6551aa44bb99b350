# The newest <release> of the metainfo must be the CMake project version, the
# one place the version is set (releases are listed newest first).
cmake_minimum_required(VERSION 3.25)
file(READ ${METAINFO} xml)
if(NOT xml MATCHES "<release[ \t\n]+version=\"([^\"]+)\"")
  message(FATAL_ERROR "${METAINFO}: no <release version=...>")
endif()
if(NOT CMAKE_MATCH_1 STREQUAL VERSION)
  message(FATAL_ERROR "${METAINFO}: newest release is ${CMAKE_MATCH_1}, the project version is ${VERSION}")
endif()
string(REGEX MATCH "<release[^>]*version=\"${CMAKE_MATCH_1}\"[^>]*>[ \t\n]*<description>" notes "${xml}")
if(NOT notes)
  message(FATAL_ERROR "${METAINFO}: release ${VERSION} has no release notes (<description>)")
endif()
