# ctest package.readme: the README's "Using rota" and "Installing" commands, as printed.
#   1. the header-only install (the ```sh block under "### Installing"), into a scratch prefix;
#   2. the pkg-config lines (the next ```sh block), compiling the consumer;
#   3. the ```cmake block's three ways (add_subdirectory, find_package on that install, FetchContent),
#      each a project of its own with the block's lines, built with -Wall -Wextra -Wfloat-equal -Werror
#      (rota's headers are system headers for a consumer).
# Only the paths are replaced: /opt/rota and build/install by scratch folders, /path/to/rota by
# this source tree (third_party/rota is a link to it), and c++ by the configured compiler.
# Arguments: -DSOURCE=<rota source> -DWORK=<scratch folder> -DCXX=<compiler> -DMAIN=<consumer main.cpp>
# -DGENERATOR=<CMake generator>.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
file(READ "${SOURCE}/README.md" readme)

# The lines of the first ```<lang> block after `after` in the README.
function(readme_block lang after out)
  string(FIND "${readme}" "${after}" at)
  if(at LESS 0)
    message(FATAL_ERROR "README.md has no '${after}'")
  endif()
  string(SUBSTRING "${readme}" ${at} -1 rest)
  string(FIND "${rest}" "```${lang}\n" open)
  if(open LESS 0)
    message(FATAL_ERROR "README.md has no ```${lang} block after '${after}'")
  endif()
  string(LENGTH "${lang}" n)
  math(EXPR open "${open} + ${n} + 4")
  string(SUBSTRING "${rest}" ${open} -1 rest)
  string(FIND "${rest}" "\n```" close)
  string(SUBSTRING "${rest}" 0 ${close} block)
  set(${out} "${block}" PARENT_SCOPE)
endfunction()

function(run_shell what script)
  message(STATUS "${what}:\n${script}")
  execute_process(COMMAND sh -e -c "${script}" WORKING_DIRECTORY "${SOURCE}" RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "the README's ${what} failed (${status})")
  endif()
endfunction()

function(substitute in out)
  string(REPLACE "/opt/rota" "${WORK}/prefix" in "${in}")
  string(REPLACE "build/install" "${WORK}/build" in "${in}")
  string(REPLACE "/path/to/rota" "${SOURCE}" in "${in}")
  set(${out} "${in}" PARENT_SCOPE)
endfunction()

# 1. The install.
readme_block(sh "### Installing" install)
substitute("${install}" install)
run_shell("header-only install" "${install}")
foreach(file include/rota/rota.hpp share/cmake/rota/rotaConfig.cmake share/pkgconfig/rota.pc)
  if(NOT EXISTS "${WORK}/prefix/${file}")
    message(FATAL_ERROR "the install has no ${file}")
  endif()
endforeach()

# 2. pkg-config.
readme_block(sh "Without CMake, the installed" pc)
substitute("${pc}" pc)
string(REPLACE "c++ -std=c++17" "\"${CXX}\" -std=c++17" pc "${pc}")
string(REPLACE " main.cpp" " \"${MAIN}\" -o \"${WORK}/pkg_config_consumer\"" pc "${pc}")
run_shell("pkg-config lines" "${pc}")
execute_process(COMMAND "${WORK}/pkg_config_consumer" RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the pkg-config consumer failed (${status})")
endif()

# 3. The CMake ways.
readme_block(cmake "## Using rota" ways)
string(REGEX MATCH "target_link_libraries\\(my_engine[^\n]*" link "${ways}")
foreach(way 1 2 3)
  math(EXPR next "${way} + 1")
  string(FIND "${ways}" "# ${way}. " begin)
  string(FIND "${ways}" "# ${next}. " end)
  if(end LESS 0)
    string(FIND "${ways}" "${link}" end)
  endif()
  math(EXPR length "${end} - ${begin}")
  string(SUBSTRING "${ways}" ${begin} ${length} lines)
  substitute("${lines}" lines)
  set(project "${WORK}/way${way}")
  file(MAKE_DIRECTORY "${project}/third_party")
  file(CREATE_LINK "${SOURCE}" "${project}/third_party/rota" SYMBOLIC)
  file(COPY "${MAIN}" DESTINATION "${project}")
  file(WRITE "${project}/CMakeLists.txt" "cmake_minimum_required(VERSION 3.25)
project(readme_way${way} LANGUAGES CXX)
add_executable(my_engine main.cpp)
target_compile_options(my_engine PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wfloat-equal -Werror>)
${lines}
${link}
")
  message(STATUS "README way ${way}:\n${lines}")
  execute_process(COMMAND "${CMAKE_COMMAND}" -S "${project}" -B "${project}/build" -G "${GENERATOR}"
      "-DCMAKE_CXX_COMPILER=${CXX}" "-DCMAKE_PREFIX_PATH=${WORK}/prefix" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
    RESULT_VARIABLE status)
  if(status EQUAL 0)
    execute_process(COMMAND "${CMAKE_COMMAND}" --build "${project}/build" RESULT_VARIABLE status)
  endif()
  if(status EQUAL 0)
    execute_process(COMMAND "${project}/build/my_engine" RESULT_VARIABLE status)
  endif()
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "the README's CMake way ${way} failed (${status})")
  endif()
endforeach()
