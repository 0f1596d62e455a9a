# vision against the recorder's truth (ctest -L vision): each game rendered at 320x240 and
# 3x pace (*.full: 640x480, human pace) with the hand, over seeds and noise levels, as PCD
# frames (*.tum: a TUM RGB-D folder), extracted, and compared with truth.json by
# vision_truth_check (pieces, places, every state and move, no identity switch).
if(NOT (TARGET games AND TARGET vision))
  return()
endif()

add_executable(vision_truth_check truth_check.cpp)
target_link_libraries(vision_truth_check PRIVATE onlooker_obs onlooker_warnings)

# name | game | game options | render options
set(TRUTH_CASES
  "hanoi3.s1.n1|hanoi|--disks 3|--seed 1 --noise 1"
  "hanoi3.s2.n0|hanoi|--disks 3|--seed 2 --noise 0"
  "hanoi4.s1.n1|hanoi|--disks 4|--seed 1 --noise 1"
  "hanoi4.s2.n1|hanoi|--disks 4|--seed 2 --noise 1"
  "hanoi4.s3.n0|hanoi|--disks 4|--seed 3 --noise 0"
  "peg2.s1.n1|peg|--pegs 2|--seed 1 --noise 1"
  "peg2.s2.n0|peg|--pegs 2|--seed 2 --noise 0 --moves random:30"
  "peg3.s1.n1|peg|--pegs 3|--seed 1 --noise 1"
  "peg3.s2.n1|peg|--pegs 3|--seed 2 --noise 1 --moves random:40"
  "coloured-hanoi.s1.n1|coloured-hanoi|--disks 4|--seed 1 --noise 1"
  "coloured-hanoi.s2.n0|coloured-hanoi|--disks 4|--seed 2 --noise 0"
  "coloured-hanoi5.s1.n1|coloured-hanoi|--disks 5|--seed 1 --noise 1 --moves random:30"
  "chess5.s1.n1.long|chess|--board 5|--seed 1 --noise 1 --moves random:120"
  "chess4.s1.n1|chess|--board 4|--seed 1 --noise 1 --moves random:30"
  "chess5.s2.n1|chess|--board 5|--seed 2 --noise 1 --moves random:30"
  "chess5.s3.n0|chess|--board 5|--seed 3 --noise 0 --moves random:30"
  # Full size (640x480) at human pace, as a Kinect records: thresholds are not tuned to the
  # small frames alone.
  "hanoi3.full|hanoi|--disks 3|--seed 4 --noise 1"
  "peg2.full|peg|--pegs 2|--seed 1 --noise 1 --moves random:40"
  # TUM RGB-D folders (--format tum: PNG colour and 16-bit depth, back-projected by vision).
  "hanoi3.s1.n1.tum|hanoi|--disks 3|--seed 1 --noise 1 --format tum"
  "peg2.s2.n1.tum|peg|--pegs 2|--seed 2 --noise 1 --moves random:30 --format tum"
  # Two players (the hands from both sides; supplies beside the board): the grid, the
  # supplies, every state and move, owners, turns and movers.
  "tic-tac-toe.s5.n1|tic-tac-toe||--seed 5 --noise 1 --play random")

foreach(spec ${TRUTH_CASES})
  onlooker_case_fields("${spec}" name game gopts ropts)
  set(size "--width 320 --height 240 --pace 3")
  if(name MATCHES "[.]full$")
    set(size "--width 640 --height 480 --pace 1")
  endif()
  add_test(NAME vision.truth.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_truth.sh $<TARGET_FILE:games>
                   $<TARGET_FILE:vision> $<TARGET_FILE:vision_truth_check>
                   ${CMAKE_CURRENT_BINARY_DIR}/work/${name} ${game} "${gopts}"
                   "${size} ${ropts}")
  set_tests_properties(vision.truth.${name} PROPERTIES LABELS vision TIMEOUT 300)
endforeach()

# The CLI on a rendered recording: -j 1/2/3 give byte-identical output; -o equal to, inside
# or around the recording is refused even with --force; --force replaces only earlier output.
add_test(NAME vision.cli.determinism_and_safety
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_cli_checks.sh $<TARGET_FILE:games>
                 $<TARGET_FILE:vision> ${CMAKE_CURRENT_BINARY_DIR}/work/cli_checks)
set_tests_properties(vision.cli.determinism_and_safety PROPERTIES LABELS vision TIMEOUT 300
                     FAIL_REGULAR_EXPRESSION "FAIL:")

# TUM RGB-D folders through the CLI: the same play rendered as PCD and as TUM extracts to the
# same states; bad TUM input (no rgb.txt, a malformed list line, a corrupt or 8-bit depth
# image, ambiguous --format auto) gives an error naming the file (and line), per-frame
# problems a warning (an error with --strict); vision inspect reads a TUM frame.
add_test(NAME vision.cli.tum
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_tum_checks.sh $<TARGET_FILE:games>
                 $<TARGET_FILE:vision> ${CMAKE_CURRENT_BINARY_DIR}/work/tum_checks)
set_tests_properties(vision.cli.tum PROPERTIES LABELS vision TIMEOUT 300 FAIL_REGULAR_EXPRESSION "FAIL:")
