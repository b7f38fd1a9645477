# Run at every build (cmake -P, from engine/CMakeLists.txt): writes OUT, a header that defines
# GROUNDED_GIT as `git describe --always --dirty --tags` of SOURCE_DIR ("unknown" outside a git
# checkout). Taken at configure time instead, the string stayed that of the last cmake run, so a
# binary built after later commits put a stale revision in every results.json. OUT is rewritten
# only when the text changes: an unchanged tree recompiles nothing.
execute_process(COMMAND git describe --always --dirty --tags
  WORKING_DIRECTORY "${SOURCE_DIR}" OUTPUT_VARIABLE describe RESULT_VARIABLE status
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT status EQUAL 0 OR NOT describe)
  set(describe unknown)
endif()
set(text "// Generated at build time by cmake/GroundedGitDescribe.cmake.\n#define GROUNDED_GIT \"${describe}\"\n")
set(old "")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
