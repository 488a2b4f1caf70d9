cmake_policy(SET CMP0057 NEW)
# Fails when a layer includes a header of a layer it may not use (docs/architecture.md: dependencies point
# down). From the bottom: base/ and kernels/ include nothing of ours (kernels: glm only, since its headers
# also compile as GLSL); geometry may use base and kernels; io uses geometry; render uses geometry, kernels
# and shaders, never io; app wires everything.

# split_rule(RULE NAME REST): "name:a|b|c" -> NAME = name, REST = a|b|c.
macro(split_rule rule name rest)
  string(REPLACE ":" ";" split_parts "${rule}")
  list(GET split_parts 0 ${name})
  list(GET split_parts 1 ${rest})
endmacro()
# sources_below(DIR VAR): the C++ and GLSL sources below DIR.
function(sources_below dir var)
  file(GLOB_RECURSE found ${dir}/*.h ${dir}/*.cpp ${dir}/*.inc ${dir}/*.glsl ${dir}/*.vert ${dir}/*.frag ${dir}/*.comp)
  set(${var} ${found} PARENT_SCOPE)
endfunction()

set(rules
  "base:kernels|geometry|io|render|app|shaders"
  "kernels:base|geometry|io|render|app|shaders"
  "geometry:io|render|app|shaders"
  "io:render|app|shaders"
  "render:io|app"
  "shaders:base|geometry|io|render|app")
set(bad "")
foreach(rule ${rules})
  split_rule("${rule}" layer forbidden)
  sources_below(${ROOT}/${layer} sources)
  foreach(f ${sources})
    file(STRINGS ${f} lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"](\\.\\./)*(${forbidden})/")
    if(lines)
      list(APPEND bad "${f}: ${lines}")
    endif()
  endforeach()
endforeach()
# kernels/ headers compile as GLSL too: besides each other they may include glm and the C++ standard
# library only (inside their `#if defined(__cplusplus)` blocks).
file(GLOB kernel_sources ${ROOT}/kernels/*.h)
foreach(f ${kernel_sources})
  file(STRINGS ${f} lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]")
  foreach(line ${lines})
    if(NOT line MATCHES "[<\"](kernels/|glm/)" AND NOT line MATCHES "<[a-z_]+>")
      list(APPEND bad "${f}: ${line} (kernels include glm and each other only)")
    endif()
  endforeach()
endforeach()
# The rooms of geometry/ (geometry/CMakeLists.txt) point down too: each may include the rooms after its colon
# (itself among them), no other.
set(rooms
  "model:model"
  "nurbs:model|nurbs"
  "subdiv:model|subdiv"
  "brep:model|brep"
  "tessellation:model|nurbs|subdiv|brep|tessellation"
  "analysis:model|nurbs|subdiv|brep|tessellation|analysis"
  "fields:model|nurbs|subdiv|brep|tessellation|analysis|fields")
set(known_rooms "")
foreach(rule ${rooms})
  split_rule("${rule}" room allowed)
  list(APPEND known_rooms ${room})
  sources_below(${ROOT}/geometry/${room} sources)
  foreach(f ${sources})
    file(STRINGS ${f} lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"geometry/")
    foreach(line ${lines})
      if(NOT line MATCHES "\"geometry/(${allowed})/")
        list(APPEND bad "${f}: ${line} (room ${room} may include ${allowed})")
      endif()
    endforeach()
  endforeach()
endforeach()
# Every geometry header lives in a room, and every room is in the list above.
file(GLOB loose ${ROOT}/geometry/*.h ${ROOT}/geometry/*.cpp)
foreach(f ${loose})
  list(APPEND bad "${f}: geometry/ sources live in a room (geometry/ROOM/)")
endforeach()
file(GLOB room_dirs LIST_DIRECTORIES true ${ROOT}/geometry/*)
foreach(d ${room_dirs})
  get_filename_component(name ${d} NAME)
  if(IS_DIRECTORY ${d} AND NOT name IN_LIST known_rooms)
    list(APPEND bad "${d}: a room that tests/check_layering.cmake does not list")
  endif()
endforeach()
# Private headers (ROOM/internal/, listed as PRIVATE_HEADERS in ROOM/room.cmake) are included from their own
# room and from tests only.
foreach(layer base kernels geometry io render app benchmarks shaders)
  sources_below(${ROOT}/${layer} sources)
  foreach(f ${sources})
    file(STRINGS ${f} lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"geometry/[a-z_]+/internal/")
    foreach(line ${lines})
      string(REGEX MATCH "geometry/[a-z_]+/" owner "${line}")
      string(FIND "${f}" "${ROOT}/${owner}" at)
      if(NOT at EQUAL 0)
        list(APPEND bad "${f}: ${line} (a private header of ${owner}, for that room and its tests only)")
      endif()
    endforeach()
  endforeach()
endforeach()

if(bad)
  string(REPLACE ";" "\n" msg "${bad}")
  message(FATAL_ERROR "layering violations (a layer includes one it may not use):\n${msg}")
endif()
message(STATUS "layering ok")
