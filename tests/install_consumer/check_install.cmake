# Installs texgraph into a scratch prefix, builds tests/install_consumer/app against it with find_package, runs
# the program with validation on, and checks that it wrote a real image and reported no validation message;
# then runs the program that links only texgraph::core and checks that it lowered both forms.
foreach(var BUILD_DIR APP_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "${var} is not set")
  endif()
endforeach()

function(run_step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "step failed (${result}): ${ARGN}\n${output}")
  endif()
  set(step_output "${output}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
run_step(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
# A library built under the sanitizers (./texgraph test --sanitize) needs a program built the same way: the
# sanitizer runtime must be the first library the program loads.
set(sanitizer_flags)
if(SANITIZER_FLAGS)
  set(sanitizer_flags "-DCMAKE_CXX_FLAGS=${SANITIZER_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${SANITIZER_FLAGS}")
endif()
run_step(${CMAKE_COMMAND} -S ${APP_DIR} -B ${WORK_DIR}/build -G Ninja -DCMAKE_BUILD_TYPE=Release
         -DCMAKE_PREFIX_PATH=${prefix} ${sanitizer_flags})
run_step(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
# Nothing points it at the source tree: it must find the shaders that were installed next to the library.
run_step(${CMAKE_COMMAND} -E env --unset=TEXGRAPH_SHADER_DIR TEXGRAPH_VALIDATION=1
         XDG_CACHE_HOME=${WORK_DIR}/cache ${CMAKE_COMMAND} -E chdir ${WORK_DIR} ${WORK_DIR}/build/sphere)
if(step_output MATCHES "validation (error|warning)")
  message(FATAL_ERROR "the installed program reported validation messages:\n${step_output}")
endif()
if(NOT EXISTS ${WORK_DIR}/sphere.png)
  message(FATAL_ERROR "the installed program wrote no sphere.png")
endif()
file(SIZE ${WORK_DIR}/sphere.png size)
# A blank 512x512 PNG compresses to a few hundred bytes; the checkered sphere to tens of kilobytes.
if(size LESS 8000)
  message(FATAL_ERROR "sphere.png is only ${size} bytes: nothing was rendered")
endif()
# texgraph::core alone: both forms of a light-mapped surface lowered for a device described in the program.
run_step(${CMAKE_COMMAND} -E chdir ${WORK_DIR} ${WORK_DIR}/build/plan)
# The two stages fuse into one pass, or take a pass each, and one more presents the accumulated result.
if(NOT step_output MATCHES "multitexture \\(requested multitexture\\)[^\n]*, 1 pass\n" OR
   NOT step_output MATCHES "multipass \\(requested multipass\\)[^\n]*, 3 passes\n")
  message(FATAL_ERROR "the installed core's plan program printed no plans:\n${step_output}")
endif()
message(STATUS "installed package works: sphere.png is ${size} bytes; the core alone lowers both forms")
