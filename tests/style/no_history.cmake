cmake_minimum_required(VERSION 3.20)
# Style.NoIssueNumbersInTheSources: history lives in git. No source, script, lesson or README of
# the project names an "issue N" (a tracker the repository does not hold); a comment says what the
# code does and why, now. Run as cmake -DROOT=<source dir> -P no_history.cmake.
set(found "")
file(GLOB_RECURSE files LIST_DIRECTORIES false
     RELATIVE ${ROOT}
     ${ROOT}/core/* ${ROOT}/ui/* ${ROOT}/app/* ${ROOT}/tests/* ${ROOT}/lessons/* ${ROOT}/scripts/*
     ${ROOT}/packaging/* ${ROOT}/CMakeLists.txt ${ROOT}/*.md)
foreach(f IN LISTS files)
  if(f MATCHES "node_modules/|/screenshots/|/golden/|/fixtures/|/corpus/|\\.(png|pdf|svg|obj|wasm|gz|ico)$")
    continue()
  endif()
  file(STRINGS ${ROOT}/${f} lines REGEX "[Ii]ssues? [0-9]")
  foreach(l IN LISTS lines)
    string(STRIP "${l}" l)
    string(APPEND found "  ${f}: ${l}\n")
  endforeach()
endforeach()
if(found)
  message(FATAL_ERROR "history in the sources (say what the code does, not which issue asked for it):\n${found}")
endif()
