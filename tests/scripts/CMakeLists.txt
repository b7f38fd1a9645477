# The scripts that write documentation from runs (scripts/reproducing-tables).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME ReproducingTables.RewritesOnlyTheTablesItHasRunsFor
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/reproducing_tables_test.py
                 ${PROJECT_SOURCE_DIR}/scripts/reproducing-tables)
set_tests_properties(ReproducingTables.RewritesOnlyTheTablesItHasRunsFor PROPERTIES LABELS unit)
# `grounded run --profile` and `grounded profile RUN`.
add_test(NAME GroundedProfile.PrintsTheRunsTimePerNode
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/grounded_profile_test.sh $<TARGET_FILE:grounded>
                 ${PROJECT_SOURCE_DIR}/graphs/examples/occurrence_csv.yaml ${PROJECT_BINARY_DIR}/test-tmp/grounded-profile)
set_tests_properties(GroundedProfile.PrintsTheRunsTimePerNode PROPERTIES LABELS unit)
# scripts/figures on a small run of every chapter graph and of chapter 5's follow-ups (~40 s).
add_test(NAME Figures.DrawsEveryChaptersFigures
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/figures_test.py $<TARGET_FILE:grounded>
                 ${PROJECT_SOURCE_DIR}/scripts ${PROJECT_SOURCE_DIR}/graphs ${PROJECT_BINARY_DIR}/test-tmp/figures)
set_tests_properties(Figures.DrawsEveryChaptersFigures PROPERTIES LABELS graph)
# What `grounded run` prints on stderr into a log file, and with --quiet.
add_test(NAME GroundedRun.PrintsPlainLinesIntoALog
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/grounded_run_output_test.sh $<TARGET_FILE:grounded>
                 ${PROJECT_SOURCE_DIR}/graphs/examples/occurrence_csv.yaml ${PROJECT_BINARY_DIR}/test-tmp/grounded-run-output)
set_tests_properties(GroundedRun.PrintsPlainLinesIntoALog PROPERTIES LABELS unit)
# A real robot's driver lines reach the run's display (the emulated WAM over UDP in a second process).
add_test(NAME GroundedRun.PrintsTheRobotDriversLinesThroughItsDisplay
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/grounded_run_robot_lines_test.sh $<TARGET_FILE:grounded>
                 $<TARGET_FILE:grounded_wam_emulator> ${PROJECT_BINARY_DIR}/test-tmp/grounded-run-robot-lines)
set_tests_properties(GroundedRun.PrintsTheRobotDriversLinesThroughItsDisplay PROPERTIES LABELS unit SKIP_RETURN_CODE 77)
# `--seed` refuses what is not a whole number in 0..2^64-1.
add_test(NAME GroundedRun.RefusesASeedThatIsNotAWholeNumberInRange
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/grounded_seed_test.sh $<TARGET_FILE:grounded>
                 ${PROJECT_SOURCE_DIR}/graphs/quickstart.yaml ${PROJECT_BINARY_DIR}/test-tmp/grounded-seed)
set_tests_properties(GroundedRun.RefusesASeedThatIsNotAWholeNumberInRange PROPERTIES LABELS unit)
# Ctrl-C during a run: complete log, results.json marked interrupted, the interrupt said first, exit 130.
add_test(NAME GroundedRun.AnInterruptKeepsWhatWasRecordedAndSaysSo
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/grounded_interrupt_test.sh $<TARGET_FILE:grounded>
                 ${PROJECT_SOURCE_DIR}/graphs/ch6_dependency.yaml ${PROJECT_BINARY_DIR}/test-tmp/grounded-interrupt)
set_tests_properties(GroundedRun.AnInterruptKeepsWhatWasRecordedAndSaysSo PROPERTIES LABELS graph TIMEOUT 600)
# `grounded diff`: the same results across thread counts and on replay; changes named by path.
add_test(NAME GroundedDiff.TellsTheSameResultsFromChangedOnes
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/grounded_diff_test.sh $<TARGET_FILE:grounded>
                 ${PROJECT_SOURCE_DIR}/graphs/quickstart.yaml ${PROJECT_BINARY_DIR}/test-tmp/grounded-diff)
set_tests_properties(GroundedDiff.TellsTheSameResultsFromChangedOnes PROPERTIES LABELS unit)
