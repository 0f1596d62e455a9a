# Two tiers (STYLE.md §8): doctest unit tests per module, and golden tests (case.pl +
# case.expected) run through the real CLI, where a crash fails even if the output matches.

add_library(onlooker_doctest_main STATIC doctest_main.cpp)
target_link_libraries(onlooker_doctest_main PUBLIC doctest::doctest)

# Case lists register one test per entry "field|field|...": onlooker_case_fields(<spec>
# <var>[=<default>]...) sets each variable, in order, to its field of the spec, or to its
# default (empty without one) where the spec has fewer fields. Used here and in e2e/ and
# vision_truth/.
function(onlooker_case_fields spec)
  string(REPLACE "|" ";" fields "${spec}")
  list(LENGTH fields count)
  set(i 0)
  foreach(arg IN LISTS ARGN)
    string(FIND "${arg}" "=" eq)
    if(eq EQUAL -1)
      set(var "${arg}")
      set(value "")
    else()
      string(SUBSTRING "${arg}" 0 ${eq} var)
      math(EXPR start "${eq} + 1")
      string(SUBSTRING "${arg}" ${start} -1 value)
    endif()
    if(i LESS count)
      list(GET fields ${i} value)
    endif()
    set(${var} "${value}" PARENT_SCOPE)
    math(EXPR i "${i} + 1")
  endforeach()
endfunction()

# One unit-test binary per module, from tests/<module>/*.cpp.
function(onlooker_module_tests module)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${module} ${sources})
  target_link_libraries(test_${module} PRIVATE onlooker_doctest_main onlooker_${module}
                                               onlooker_warnings ${ARGN})
  target_compile_definitions(test_${module} PRIVATE
    ONLOOKER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ONLOOKER_CONFORMANCE_DIR="${PROJECT_SOURCE_DIR}/tests/data/inriasuite")
  add_test(NAME ${module}.unit COMMAND test_${module})
  set_tests_properties(${module}.unit PROPERTIES LABELS ${module})
endfunction()

onlooker_module_tests(logic nlohmann_json::nlohmann_json)
if(TARGET onlooker_obs)
  onlooker_module_tests(obs nlohmann_json::nlohmann_json)
endif()
if(TARGET onlooker_games)
  onlooker_module_tests(games onlooker_obs)
endif()
if(TARGET onlooker_vision)
  onlooker_module_tests(vision onlooker_obs)
  # Unit tests of the sequence stages (test_refusals.cpp) read their internal header.
  target_include_directories(test_vision PRIVATE ${PROJECT_SOURCE_DIR}/vision/src)
endif()

# `vision report` in headless Chromium (tests/vision/report_browser.sh): a rendered Hanoi
# recording through extract, learn, check and play, its report opened, screenshotted and
# checked (no console messages, nothing fetched, a picture per state, every rule). Skipped
# where Chromium is missing (scripts/deps.sh installs it).
if(TARGET games AND TARGET vision AND TARGET ilp)
  add_test(NAME vision.report.browser
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/vision/report_browser.sh $<TARGET_FILE:games>
                   $<TARGET_FILE:vision> $<TARGET_FILE:ilp> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/work/report_browser)
  set_tests_properties(vision.report.browser PROPERTIES LABELS vision TIMEOUT 300 SKIP_RETURN_CODE 77
                       FAIL_REGULAR_EXPRESSION "FAIL:")
endif()

# `vision extract` with degenerate frames through the real CLI: skipped with warnings kept in
# states.json, exit 0; --strict fails and writes nothing (a separate binary: it runs `vision`).
if(TARGET vision)
  add_executable(test_vision_degenerate_cli vision/cli/test_degenerate.cpp)
  target_link_libraries(test_vision_degenerate_cli PRIVATE onlooker_doctest_main onlooker_vision onlooker_obs
                                                           onlooker_warnings)
  target_compile_definitions(test_vision_degenerate_cli PRIVATE ONLOOKER_VISION="$<TARGET_FILE:vision>")
  add_dependencies(test_vision_degenerate_cli vision)
  add_test(NAME vision.degenerate_cli COMMAND test_vision_degenerate_cli)
  set_tests_properties(vision.degenerate_cli PROPERTIES LABELS vision TIMEOUT 300)
endif()

# `ilp run` flushes standard output on SIGTERM and SIGINT (a separate binary: it runs the
# real `ilp` in a child process).
if(TARGET ilp)
  add_executable(test_logic_signal_flush logic/cli/test_signal_flush.cpp)
  target_link_libraries(test_logic_signal_flush PRIVATE onlooker_doctest_main onlooker_warnings)
  target_compile_definitions(test_logic_signal_flush PRIVATE ONLOOKER_ILP="$<TARGET_FILE:ilp>")
  add_dependencies(test_logic_signal_flush ilp)
  add_test(NAME logic.signal_flush COMMAND test_logic_signal_flush)
  set_tests_properties(logic.signal_flush PROPERTIES LABELS logic)

  # `ilp learn --node-limit/--time-limit`: exit 3, the message, the theory so far written.
  add_executable(test_logic_learn_limit logic/cli/test_learn_limit.cpp)
  target_link_libraries(test_logic_learn_limit PRIVATE onlooker_doctest_main onlooker_logic
                                                       onlooker_warnings)
  target_compile_definitions(test_logic_learn_limit PRIVATE ONLOOKER_ILP="$<TARGET_FILE:ilp>"
                             ONLOOKER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(test_logic_learn_limit ilp)
  add_test(NAME logic.learn_limit COMMAND test_logic_learn_limit)
  set_tests_properties(logic.learn_limit PROPERTIES LABELS logic)

  # `ilp run --memory 64`: endless growth raises resource_error(memory) and the process's
  # peak memory stays within the cap (a child process per program).
  add_executable(test_logic_memory_cap logic/cli/test_memory_cap.cpp)
  target_link_libraries(test_logic_memory_cap PRIVATE onlooker_doctest_main onlooker_warnings)
  target_compile_definitions(test_logic_memory_cap PRIVATE ONLOOKER_ILP="$<TARGET_FILE:ilp>")
  add_dependencies(test_logic_memory_cap ilp)
  add_test(NAME logic.memory_cap COMMAND test_logic_memory_cap)
  set_tests_properties(logic.memory_cap PROPERTIES LABELS logic TIMEOUT 600)
endif()

# Golden tests: tests/golden/<module>/<case>.pl run with `ilp run <case>.pl -g main`
# (or the command in <case>.cmd), stdout+stderr compared with <case>.expected.
file(GLOB golden_cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/golden/logic/*.pl)
foreach(case ${golden_cases})
  get_filename_component(name ${case} NAME_WE)
  add_test(NAME logic.golden.${name}
           COMMAND ${CMAKE_COMMAND} -DILP=$<TARGET_FILE:ilp> -DCASE=${case}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/golden/run_golden.cmake)
  set_tests_properties(logic.golden.${name} PROPERTIES LABELS logic)
endforeach()

# The public ILP suite (tests/data/ilp/public/MANIFEST.json): ilp learn beside the theory
# Aleph learns on each problem, compared by coverage on training and held-out examples.
add_executable(ilp_suite ilp_suite/ilp_suite.cpp)
target_link_libraries(ilp_suite PRIVATE onlooker_logic nlohmann_json::nlohmann_json CLI11::CLI11
                                        onlooker_warnings)
add_test(NAME logic.ilp_suite
         COMMAND ilp_suite --manifest ${CMAKE_CURRENT_SOURCE_DIR}/data/ilp/public/MANIFEST.json)
set_tests_properties(logic.ilp_suite PROPERTIES LABELS logic TIMEOUT 300)

# GDL checked by someone else's reasoner (tests/gdl/): `games export gdl` of a learned
# state-reading theory, translated to ASP; clingo's legal moves, successors, goal and
# terminal in every state it reaches are compared with the game model's. Skipped (77) where
# clingo is missing (Debian's gringo package; scripts/deps.sh).
# Hanoi 3 and peg 3+3 learn from their stored recordings (tests/data/games/states/), and the
# same theories play Hanoi 4 and peg 2+2 with the model's facts (peg 2+2's own recording gives
# no exact legal/4, docs/e2e.md); coloured Hanoi reads tests/e2e/expected/coloured_hanoi.pl,
# the theory e2e.coloured-hanoi learns. A Hanoi theory without the size condition, and the
# Hanoi 3 export with next, init or the goal broken, must be found different. e2e/run_case.sh runs the same check on each e2e case's learned theory.
if(TARGET games AND TARGET ilp AND TARGET onlooker_games)
  add_executable(gdl_clingo_check gdl/gdl_clingo_check.cpp)
  target_link_libraries(gdl_clingo_check PRIVATE onlooker_games onlooker_warnings)
  set(GDL_STATES ${CMAKE_CURRENT_SOURCE_DIR}/data/games/states)
  set(GDL_TWO ${CMAKE_CURRENT_SOURCE_DIR}/gdl/two_player)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/gdl_wrong_hanoi.pl
       "legal(A,B,C,D) :- top_at(A,B,C), empty(A,D).\nlegal(A,B,C,D) :- top_at(A,B,C), top_at(A,_,D).\n")
  set(GDL_CASES
    "hanoi3|hanoi|--disks 3|learn:${GDL_STATES}/hanoi3|${GDL_STATES}/hanoi3"
    "hanoi4|hanoi|--disks 4|learn:${GDL_STATES}/hanoi3|"
    "peg3|peg|--pegs 3|learn:${GDL_STATES}/peg3|${GDL_STATES}/peg3"
    "peg2|peg|--pegs 2|learn:${GDL_STATES}/peg3|"
    "coloured-hanoi|coloured-hanoi|--disks 5|${CMAKE_CURRENT_SOURCE_DIR}/e2e/expected/coloured_hanoi.pl|"
    "wrong-hanoi|hanoi|--disks 3|${CMAKE_CURRENT_BINARY_DIR}/gdl_wrong_hanoi.pl||--expect-different"
    # The learned Hanoi 3 export broken by hand: the moved disk at To's height (not above it),
    # a disk moved in init, the goal in another state.
    "broken-next|hanoi|--disks 3|learn:${GDL_STATES}/hanoi3|${GDL_STATES}/hanoi3|--expect-different|s/(height ?t ?h) (succ ?h ?h1))/(height ?t ?h1) (succ ?h ?h1))/"
    "broken-init|hanoi|--disks 3|learn:${GDL_STATES}/hanoi3|${GDL_STATES}/hanoi3|--expect-different|s/(init (at c 1 3))/(init (at c 2 1))/"
    "broken-goal|hanoi|--disks 3|learn:${GDL_STATES}/hanoi3|${GDL_STATES}/hanoi3|--expect-different|s/(true (at a 3 1))/(true (at a 1 1))/"
    # Two-player games (two roles, noop for the one not to move): the theories `ilp learn`
    # learns from `games traces` (tests/gdl/two_player/; games.two_player.* learns them again),
    # compared in every reachable state (Connect Four 7x6: 300 states of seeded random games);
    # three theories wrong on purpose, whose exports must still be their own rules (two in a
    # line wins: both players' wins/2 hold, the first player's counts); and the
    # tic-tac-toe and hexapawn exports broken by hand: a draw that outranks a win, the taken
    # pawn left on the board, the turn not passed on.
    "tic-tac-toe|tic-tac-toe||${GDL_TWO}/tic_tac_toe.pl|"
    "hexapawn|hexapawn||${GDL_TWO}/hexapawn.pl|"
    "connect-four|connect-four|--columns 7 --rows 6|${GDL_TWO}/connect_four.pl||||--sample 300"
    "wrong-tic-tac-toe|tic-tac-toe||${GDL_TWO}/wrong_tic_tac_toe.pl||--expect-different"
    "wrong-hexapawn|hexapawn||${GDL_TWO}/wrong_hexapawn.pl||--expect-different"
    "wrong-two-in-line|tic-tac-toe||${GDL_TWO}/wrong_tic_tac_toe_two.pl||--expect-different"
    "broken-draw|tic-tac-toe||${GDL_TWO}/tic_tac_toe.pl||--expect-different|s/(role ?r) (not decided))/(role ?r) draw)/"
    "broken-capture|hexapawn||${GDL_TWO}/hexapawn.pl||--expect-different|s/(aside ?a ?op) //"
    "broken-turn|tic-tac-toe||${GDL_TWO}/tic_tac_toe.pl||--expect-different|s/(turn_after o x)/(turn_after o o)/")
  foreach(spec ${GDL_CASES})
    onlooker_case_fields("${spec}" name game gopts theory obs expect edit check_opts)
    add_test(NAME games.gdl.${name}
             COMMAND ${CMAKE_COMMAND} -E env GAMES=$<TARGET_FILE:games> ILP=$<TARGET_FILE:ilp>
                     CHECK=$<TARGET_FILE:gdl_clingo_check> SRC=${PROJECT_SOURCE_DIR}
                     WORK=${CMAKE_CURRENT_BINARY_DIR}/work "CHECK_OPTS=${check_opts}"
                     bash ${CMAKE_CURRENT_SOURCE_DIR}/gdl/gdl_clingo.sh ${name} ${game} "${gopts}"
                     "${theory}" "${obs}" ${expect} "${edit}")
    set_tests_properties(games.gdl.${name} PROPERTIES LABELS games TIMEOUT 300 SKIP_RETURN_CODE 77
                         FAIL_REGULAR_EXPRESSION "GDL FAIL")
  endforeach()
endif()

# Two-player games from traces to play through the command-line tools
# (tests/games/two_player_pipeline.sh): games traces, ilp learn (the theory must be the one
# stored in tests/gdl/two_player/, which games.gdl.* gives clingo), games check at precision
# and recall 1, games play over the learned rules against random (and perfect) opponents, 3
# games a side. Tic-tac-toe never loses; hexapawn throws no forced win against the perfect
# player; Connect Four is learned on 4x4, checked on 300 sampled 7x6 states, and plays 7x6
# at depth 2 without a loss against random play.
# name | traces options | game options | stored theory | check options | play options |
# opponents | opponents it must not lose to
if(TARGET games AND TARGET ilp)
  set(TWO_PLAYER_CASES
    "tic-tac-toe|--games 2 --seed 1||tic_tac_toe.pl|||random perfect|random perfect"
    "hexapawn|--games 20 --seed 1||hexapawn.pl|||random perfect|"
    "connect-four|--columns 4 --rows 4 --games 10 --seed 1|--columns 7 --rows 6|connect_four.pl|--sample 300|--depth 2|random|random")
  foreach(spec ${TWO_PLAYER_CASES})
    onlooker_case_fields("${spec}" game topts gopts expected copts popts opponents no_loss)
    add_test(NAME games.two_player.${game}
             COMMAND ${CMAKE_COMMAND} -E env GAMES=$<TARGET_FILE:games> ILP=$<TARGET_FILE:ilp>
                     SRC=${PROJECT_SOURCE_DIR} WORK=${CMAKE_CURRENT_BINARY_DIR}/work
                     bash ${CMAKE_CURRENT_SOURCE_DIR}/games/two_player_pipeline.sh ${game} "${topts}"
                     "${gopts}" ${CMAKE_CURRENT_SOURCE_DIR}/gdl/two_player/${expected} "${copts}"
                     "${popts}" "${opponents}" "${no_loss}")
    set_tests_properties(games.two_player.${game} PROPERTIES LABELS games TIMEOUT 600
                         FAIL_REGULAR_EXPRESSION "PIPELINE FAIL")
  endforeach()
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/conformance/CMakeLists.txt)
  add_subdirectory(conformance)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)  # only with -DONLOOKER_FUZZ=ON and clang
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/e2e/CMakeLists.txt)
  add_subdirectory(e2e)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/vision_truth/CMakeLists.txt)
  add_subdirectory(vision_truth)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/vision_matrix/CMakeLists.txt)
  add_subdirectory(vision_matrix)  # after vision_truth: it uses vision_truth_check
endif()

