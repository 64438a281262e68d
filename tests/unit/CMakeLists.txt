# One GoogleTest executable per library; each registered with CTest.
foreach(suite surface retile cracks tracking)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
        add_subdirectory(${suite})
    endif()
endforeach()
