# The end-to-end suite (ctest -L e2e): every game rendered with the hand and sensor noise,
# seen by `vision extract`, learned by `ilp learn`, the theory compared with the expected
# one, checked by `games check` (precision and recall 1.0) and played by `games play`.
# Frames are 320x240 at 3x human pace to stay inside CI's budget; bench/bench_pipeline
# runs the full-size pipeline. docs/e2e.md describes the cases and their figures.
if(NOT (TARGET games AND TARGET ilp AND TARGET vision AND TARGET onlooker_logic))
  message(STATUS "e2e suite: needs the games, vision and ilp binaries; not added")
  return()
endif()

add_executable(theory_equal theory_equal.cpp)
target_link_libraries(theory_equal PRIVATE onlooker_logic onlooker_warnings)

set(E2E_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
set(E2E_RENDER "--width 320 --height 240 --pace 3 --seed 1")
set(E2E_ENV
  GAMES=$<TARGET_FILE:games> VISION=$<TARGET_FILE:vision> ILP=$<TARGET_FILE:ilp>
  THEORY_EQUAL=$<TARGET_FILE:theory_equal> SRC=${PROJECT_SOURCE_DIR} WORK=${E2E_WORK})
if(TARGET gdl_clingo_check)  # the GDL export read by clingo (tests/gdl/)
  list(APPEND E2E_ENV GDL_CHECK=$<TARGET_FILE:gdl_clingo_check>)
endif()
set(E2E_EXPECTED ${CMAKE_CURRENT_SOURCE_DIR}/expected)

# name | game | game options | expected theory | puzzle or free play | extra render options |
# the state-free move predicates for the first games check/play (Hanoi: the thesis' on/2 +
# fromto/5; vision also writes move/3 examples there, see docs/e2e.md; elsewhere move/3 +
# fromto/5) | least precision of that check (default 1; chess 0.96: the thesis' bishop rule
# has no clear-path condition, so it allows moves through other pieces — move/3 examples
# never show that condition). run_case.sh then checks and plays with legal/4 alone (reads the
# state, no filter), precision and recall 1 for every case, and exports it as GDL, which
# clingo must find identical to the model (tests/gdl/gdl_clingo.sh). Every recording ends
# where its game is won (coloured Hanoi: 30 random moves, then a shortest way to the goal),
# so the learned goal/1 must be the model's goal; chess is free play (the goal is reported as
# the model having none) — start/1 must be the model's start everywhere. An optional ninth
# field replaces E2E_RENDER's size and pace (issue 13's held-out recorders).
set(E2E_HANOI_USE "--use on/2 --use fromto/5")
set(E2E_FLAT_USE "--use move/3 --use fromto/5")
set(E2E_CASES
  "hanoi3|hanoi|--disks 3|hanoi.pl|puzzle||${E2E_HANOI_USE}"
  "hanoi4|hanoi|--disks 4|hanoi.pl|puzzle||${E2E_HANOI_USE}"
  "peg3|peg|--pegs 3|peg.pl|puzzle||${E2E_FLAT_USE}"
  "coloured-hanoi|coloured-hanoi|--disks 5|coloured_hanoi.pl|puzzle|--moves random:30+optimal|${E2E_HANOI_USE}"
  "chess|chess|--board 5|chess.pl|free|--moves random:120|${E2E_FLAT_USE}|0.96"
  # Pieces that move by themselves (the thesis' BlenSor data): no hand brackets a move, so
  # a state is any run of quiet frames as long as the frame rate makes a still piece.
  "nohand.hanoi3|hanoi|--disks 3|hanoi.pl|puzzle|--no-hand|${E2E_HANOI_USE}"
  "nohand.peg3|peg|--pegs 3|peg.pl|puzzle|--no-hand|${E2E_FLAT_USE}"
  # The camera 2 m from the board (the matrix's far end) at a Kinect's own 640x480: a pixel
  # is 3.9 mm at the table and the depth noise 5.6 mm; the smallest disk still shows in 69
  # pixels (vision_truth_check --visibility), so the recording is one vision must see whole.
  "far.hanoi3|hanoi|--disks 3|hanoi.pl|puzzle|--cam-distance 2.0|${E2E_HANOI_USE}|1|--width 640 --height 480 --pace 3 --seed 1"
  # Peg's places 6 cm apart seen from 2 m: the board's position noise is a footprint
  # centre's (half a pixel, sigma over the root of a piece's least points), not a single
  # point's 6 mm sigma, which merged neighbouring places (4 found of 7).
  "far.peg3|peg|--pegs 3|peg.pl|puzzle|--cam-distance 2.0|${E2E_FLAT_USE}|1|--width 640 --height 480 --pace 3 --seed 1")

set(E2E_NAMES)
foreach(spec ${E2E_CASES})
  onlooker_case_fields("${spec}" name game gopts expected kind extra use min_precision=1
                       "render=${E2E_RENDER}")
  add_test(NAME e2e.${name}
           COMMAND ${CMAKE_COMMAND} -E env ${E2E_ENV} MIN_PRECISION=${min_precision}
                   bash ${CMAKE_CURRENT_SOURCE_DIR}/run_case.sh ${name} ${game} "${gopts}"
                   ${E2E_EXPECTED}/${expected} ${kind} "${render} ${extra}" "${use}")
  list(APPEND E2E_NAMES e2e.${name})
endforeach()

# One move seen wrongly: the noise setting still yields the Hanoi rules and reports the
# injected example as uncovered.
add_test(NAME e2e.tracking-error
         COMMAND ${CMAKE_COMMAND} -E env ${E2E_ENV}
                 bash ${CMAKE_CURRENT_SOURCE_DIR}/run_case.sh --tracking-error tracking-error hanoi
                 "--disks 3" ${E2E_EXPECTED}/hanoi.pl "${E2E_RENDER}" "${E2E_HANOI_USE}")
list(APPEND E2E_NAMES e2e.tracking-error)

# The state-reading theory from stored recordings (vision's output of the hanoi3 and peg3
# cases, tests/data/games/states/): learned, compared with the expected rules and checked
# with no filter, without rendering.
foreach(spec "hanoi3|hanoi|--disks 3|hanoi.pl" "peg3|peg|--pegs 3|peg.pl")
  onlooker_case_fields("${spec}" name game gopts expected)
  add_test(NAME e2e.states.${name}
           COMMAND ${CMAKE_COMMAND} -E env ${E2E_ENV}
                   bash ${CMAKE_CURRENT_SOURCE_DIR}/learn_states.sh ${name} ${game} "${gopts}"
                   ${E2E_EXPECTED}/${expected})
  list(APPEND E2E_NAMES e2e.states.${name})
endforeach()

# Several recordings at once (scripts/extract_all.sh, GNU parallel): 8 random games of 3
# moves of 3-disk Hanoi; peg 2+2 from two optimal games (one game is not enough, docs/e2e.md).
# The random games end anywhere, not where the game is won: extracted with --no-goal (their
# final states are not goals, so the learned goal/1 could not be the model's).
add_test(NAME e2e.many.hanoi3
         COMMAND ${CMAKE_COMMAND} -E env ${E2E_ENV} EXTRACT_OPTS=--no-goal
                 bash ${CMAKE_CURRENT_SOURCE_DIR}/run_many.sh many-hanoi3 hanoi "--disks 3"
                 ${E2E_EXPECTED}/hanoi_legal.pl puzzle "--width 320 --height 240 --pace 3 --moves random:3"
                 1 2 3 4 5 6 7 8)
add_test(NAME e2e.many.peg2
         COMMAND ${CMAKE_COMMAND} -E env ${E2E_ENV} GOAL=model
                 bash ${CMAKE_CURRENT_SOURCE_DIR}/run_many.sh many-peg2 peg "--pegs 2"
                 ${E2E_EXPECTED}/peg.pl puzzle "--width 320 --height 240 --pace 3" 1 2)
list(APPEND E2E_NAMES e2e.many.hanoi3 e2e.many.peg2)
# Chess 5x5 from two games of 20 random moves (40 moves, docs/e2e.md's moves-needed table).
add_test(NAME e2e.many.chess
         COMMAND ${CMAKE_COMMAND} -E env ${E2E_ENV}
                 bash ${CMAKE_CURRENT_SOURCE_DIR}/run_many.sh many-chess chess "--board 5"
                 ${E2E_EXPECTED}/chess.pl free "--width 320 --height 240 --pace 3 --moves random:20" 1 2)
list(APPEND E2E_NAMES e2e.many.chess)
# Hanoi 4 and peg 3+3 from their optimal game recorded twice (two independent observations
# of the same 15 moves): items 1-4 of issue 14 over several recordings for these games too.
add_test(NAME e2e.many.hanoi4
         COMMAND ${CMAKE_COMMAND} -E env ${E2E_ENV} GOAL=model
                 bash ${CMAKE_CURRENT_SOURCE_DIR}/run_many.sh many-hanoi4 hanoi "--disks 4"
                 ${E2E_EXPECTED}/hanoi.pl puzzle "--width 320 --height 240 --pace 3" 1 2)
add_test(NAME e2e.many.peg3
         COMMAND ${CMAKE_COMMAND} -E env ${E2E_ENV} GOAL=model
                 bash ${CMAKE_CURRENT_SOURCE_DIR}/run_many.sh many-peg3 peg "--pegs 3"
                 ${E2E_EXPECTED}/peg.pl puzzle "--width 320 --height 240 --pace 3" 1 2)
list(APPEND E2E_NAMES e2e.many.hanoi4 e2e.many.peg3)
# Coloured Hanoi, 5 disks, from two games of 15 random moves, each then a shortest way to the goal.
add_test(NAME e2e.many.coloured-hanoi
         COMMAND ${CMAKE_COMMAND} -E env ${E2E_ENV} GOAL=model
                 bash ${CMAKE_CURRENT_SOURCE_DIR}/run_many.sh many-coloured-hanoi coloured-hanoi "--disks 5"
                 ${E2E_EXPECTED}/coloured_hanoi.pl puzzle
                 "--width 320 --height 240 --pace 3 --moves random:15+optimal" 1 2)
list(APPEND E2E_NAMES e2e.many.coloured-hanoi)

# Two players (issue 15): one game, the hands of both players from their sides of the table;
# the extraction must equal the truth (grid, supplies, put-aside places, owners, turns) and
# vision's clause set, in `games traces`' vocabulary, must teach the rules traces of the
# game teach (tests/e2e/run_two_player.sh).
# name | game | render options | expected theory | extract options
set(E2E_TWO_PLAYER_CASES
  "two-player.tic-tac-toe|tic-tac-toe|--seed 3 --play random|tic_tac_toe.pl|"
  # Hexapawn: three captures (each two carries, the taken pawn first), and a game without
  # one, where no piece ever rests beside the board (two players: the arms' sides).
  "two-player.hexapawn|hexapawn|--seed 5 --play random|hexapawn_captures.pl|"
  "two-player.hexapawn-steps|hexapawn|--seed 3 --play random|hexapawn_step.pl|"
  # Connect Four 5x4: 20 discs, two supplies laid out flat; red wins in 11 moves, before any
  # disc reaches the top row (the grid extended over the board's footprint).
  "two-player.connect-four|connect-four|--columns 5 --rows 4 --seed 3 --play random|connect_four_one_game.pl|")
foreach(spec ${E2E_TWO_PLAYER_CASES})
  string(REPLACE "|" ";" f "${spec}")
  list(GET f 0 name)
  list(GET f 1 game)
  list(GET f 2 ropts)
  list(GET f 3 expected)
  list(GET f 4 xopts)
  add_test(NAME e2e.${name}
           COMMAND ${CMAKE_COMMAND} -E env ${E2E_ENV} TRUTH_CHECK=$<TARGET_FILE:vision_truth_check>
                   bash ${CMAKE_CURRENT_SOURCE_DIR}/run_two_player.sh ${name} ${game}
                   "--width 320 --height 240 --pace 3 ${ropts}" ${E2E_EXPECTED}/${expected} "${xopts}")
  list(APPEND E2E_NAMES e2e.${name})
endforeach()

# Two players over several recorded games (issue 15 item 5, "from a few recorded games"):
# the rules learned from vision's clause sets of all of them must be the game's in every
# reachable state (games check). Hexapawn needs 12 random games for its capture (from 10
# the capture keeps a condition the few captures seen all met), Connect Four 5x4 three,
# one of them drawn (tests/e2e/run_two_player_many.sh; docs/two-player.md).
add_test(NAME e2e.many.two-player.hexapawn
         COMMAND ${CMAKE_COMMAND} -E env ${E2E_ENV}
                 bash ${CMAKE_CURRENT_SOURCE_DIR}/run_two_player_many.sh many-two-player-hexapawn hexapawn ""
                 "--width 320 --height 240 --pace 3 --play random" 1 2 3 4 5 6 7 8 9 10 11 12)
add_test(NAME e2e.many.two-player.connect-four
         COMMAND ${CMAKE_COMMAND} -E env ${E2E_ENV}
                 bash ${CMAKE_CURRENT_SOURCE_DIR}/run_two_player_many.sh many-two-player-connect-four connect-four
                 "--columns 5 --rows 4" "--width 320 --height 240 --pace 3 --play random" 1 2 3)
list(APPEND E2E_NAMES e2e.many.two-player.hexapawn e2e.many.two-player.connect-four)

set_tests_properties(${E2E_NAMES} PROPERTIES LABELS e2e TIMEOUT 900
                     FAIL_REGULAR_EXPRESSION "E2E FAIL")
# Chess's GDL check has clingo walk all 78,936 reachable states (1.2 million moves): about
# 90 s of CPU time, 5 to 10 minutes of wall time on a loaded machine (docs/e2e.md).
set_tests_properties(e2e.chess e2e.many.chess PROPERTIES TIMEOUT 2400)
# Chess plays 120 random moves: from positives alone, each knight needs enough moves of
# both shapes before its two colour-keyed rules beat shorter, over-general clauses (with 40
# moves the learner settles for `move(A,pos(B,C),pos(D,E)) :- xdiff(C,E,2).`).

# The figures table of every case that ran (docs/e2e.md quotes it).
add_test(NAME e2e.figures
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/figures.sh ${E2E_WORK})
set_tests_properties(e2e.figures PROPERTIES LABELS e2e DEPENDS "${E2E_NAMES}")
