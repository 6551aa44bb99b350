# tests of core/math
slidingarm_add_test(test_random SOURCES test_random.cpp LIBS slidingarm::core LABELS core)
slidingarm_add_test(test_signed_rank SOURCES test_signed_rank.cpp LIBS slidingarm::core LABELS core)
slidingarm_add_test(test_ranking SOURCES test_ranking.cpp LIBS slidingarm::core LABELS core)
slidingarm_add_test(test_vec SOURCES test_vec.cpp LIBS slidingarm::core LABELS core)

# The same test against scipy's, an independent implementation (Debian's python3-scipy;
# scripts/deps.sh --test installs it). Debian's own interpreter, not one earlier on PATH.
add_executable(signed_rank_probe signed_rank_probe.cpp)
slidingarm_target_settings(signed_rank_probe)
target_link_libraries(signed_rank_probe PRIVATE slidingarm::core)
find_program(SLIDINGARM_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(SLIDINGARM_SYSTEM_PYTHON3)
  add_test(NAME signed_rank_against_scipy
    COMMAND ${SLIDINGARM_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_signed_rank.py
            $<TARGET_FILE:signed_rank_probe>)
  set_tests_properties(signed_rank_against_scipy PROPERTIES LABELS core TIMEOUT 120)
else()
  message(STATUS "/usr/bin/python3 not found: signed_rank_against_scipy skipped")
endif()
