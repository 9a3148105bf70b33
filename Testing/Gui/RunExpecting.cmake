# SPDX-License-Identifier: AGPL-3.0-or-later
# cmake -DCOMMAND=<;-list> -DEXPECT=<regex> -P RunExpecting.cmake: runs COMMAND, and passes when it
# exits 0 (its own checks, an image baseline) and its output matches EXPECT (what a GUI action printed).
execute_process(COMMAND ${COMMAND} OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
message("${out}${err}")
if (NOT rc EQUAL 0)
  message(FATAL_ERROR "exit ${rc}")
endif ()
if (NOT "${out}${err}" MATCHES "${EXPECT}")
  message(FATAL_ERROR "the output does not match: ${EXPECT}")
endif ()
