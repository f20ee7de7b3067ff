# The arena's rooms, lowest first (docs/architecture.md): a file may include its own room and
# the rooms below it, never one above. Run as `cmake -DARENA_DIR=<arena> -P check_rooms.cmake`
# before the rooms are compiled (arena/CMakeLists.txt), so that a reach-up fails the build with
# the file, the line and the two rooms named; the rooms' targets link in the same order.
set(rooms io log ssl run batch report cli)

set(problems "")
foreach(room IN LISTS rooms)
  list(FIND rooms ${room} level)
  file(GLOB files ${ARENA_DIR}/${room}/*.h ${ARENA_DIR}/${room}/*.cpp)
  foreach(file IN LISTS files)
    file(STRINGS ${file} lines REGEX "^#include \"arena/")
    foreach(line IN LISTS lines)
      string(REGEX REPLACE "^#include \"arena/([^/\"]*)/?.*$" "\\1" included "${line}")
      list(FIND rooms "${included}" included_level)
      file(RELATIVE_PATH name ${ARENA_DIR}/.. ${file})
      if(included_level EQUAL -1)
        string(APPEND problems "  ${name}: ${line}: not in a room (${rooms})\n")
      elseif(included_level GREATER level)
        string(APPEND problems
               "  ${name}: ${line}: room ${room} may not include room ${included} (above it)\n")
      endif()
    endforeach()
  endforeach()
endforeach()

file(GLOB strays ${ARENA_DIR}/*.h ${ARENA_DIR}/*.cpp)
foreach(file IN LISTS strays)
  string(APPEND problems "  ${file}: arena's sources live in its rooms (${rooms})\n")
endforeach()

if(problems)
  message(FATAL_ERROR "arena rooms: includes that reach up or out:\n${problems}")
endif()
