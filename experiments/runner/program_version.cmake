# Writes OUTPUT with `git describe --always --dirty` of SOURCE, or "unknown" outside a git
# checkout. Run at every build (experiments/CMakeLists.txt), it rewrites the header only
# when the version changed, so an edit after the last commit shows as -dirty without a
# reconfigure and an unchanged version recompiles nothing.
set(version "unknown")
if(GIT_EXECUTABLE)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty WORKING_DIRECTORY ${SOURCE}
                  OUTPUT_VARIABLE described OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE result)
  if(result EQUAL 0 AND described)
    set(version "${described}")
  endif()
endif()
set(content "// Generated at build time by experiments/runner/program_version.cmake.\n#pragma once\n#define REPLAN_PROGRAM_VERSION \"${version}\"\n")
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} previous)
endif()
if(NOT previous STREQUAL content)
  file(WRITE ${OUTPUT} "${content}")
endif()
