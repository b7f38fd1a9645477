# The scripts that write documentation from runs (scripts/reproducing-tables).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME ReproducingTables.RewritesOnlyTheTablesItHasRunsFor
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/reproducing_tables_test.py
                 ${PROJECT_SOURCE_DIR}/scripts/reproducing-tables)
set_tests_properties(ReproducingTables.RewritesOnlyTheTablesItHasRunsFor PROPERTIES LABELS unit)
