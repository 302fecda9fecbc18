# A report built from the modal-basis cache is the same bytes as a cold one; a damaged cache
# entry is recomputed and changes nothing either.
# cmake -DEXE=nvhreport -DSCENARIO=file.toml -DOUT=dir -DWORKDIR=dir -P cache_warm_equals_cold.cmake
get_filename_component(stem ${SCENARIO} NAME_WE)
file(REMOVE_RECURSE ${OUT})
set(cache ${OUT}/cache)

function(run_into folder expect_in_stderr)
  execute_process(COMMAND ${EXE} run --cache ${cache} --out ${OUT}/${folder} ${SCENARIO}
                  WORKING_DIRECTORY ${WORKDIR} RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${folder} run: exit ${rc}\n${err}")
  endif()
  string(FIND "${err}" "${expect_in_stderr}" pos)
  if(pos EQUAL -1)
    message(FATAL_ERROR "${folder} run: stderr lacks '${expect_in_stderr}'\n${err}")
  endif()
endfunction()

function(same_tree a b)
  file(GLOB_RECURSE fa RELATIVE ${OUT}/${a}/${stem} ${OUT}/${a}/${stem}/*)
  file(GLOB_RECURSE fb RELATIVE ${OUT}/${b}/${stem} ${OUT}/${b}/${stem}/*)
  list(SORT fa)
  list(SORT fb)
  if(NOT fa STREQUAL fb)
    message(FATAL_ERROR "${a} and ${b} reports hold different files:\n${fa}\n${fb}")
  endif()
  list(LENGTH fa n)
  if(n LESS 3)
    message(FATAL_ERROR "the ${a} report has only ${n} files")
  endif()
  foreach(f ${fa})
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/${a}/${stem}/${f}
                            ${OUT}/${b}/${stem}/${f} RESULT_VARIABLE diff)
    if(NOT diff EQUAL 0)
      message(FATAL_ERROR "${f} differs between the ${a} and the ${b} report")
    endif()
  endforeach()
endfunction()

run_into(cold " 0 from the cache")
run_into(warm " 0 computed, ")
same_tree(cold warm)

# Damage every entry (the unit tests flip single bytes; here the files are overwritten): each is
# detected, solved again, and the report does not change.
file(GLOB_RECURSE entries ${cache}/*.nvhc)
list(LENGTH entries count)
if(count LESS 2)
  message(FATAL_ERROR "the cold run left ${count} cache entries in ${cache}; expected the modes "
                      "and the animation at least")
endif()
foreach(e ${entries})
  file(WRITE ${e} "not a cache entry")
endforeach()
run_into(damaged " 0 from the cache")
same_tree(cold damaged)
