# Benchmark executables of the geometry side; each folder's run script
# prints its table.
foreach(bench surface retile cracks)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${bench}/CMakeLists.txt)
        add_subdirectory(${bench})
    endif()
endforeach()
