add_executable(crackSurface main.cpp)
target_link_libraries(crackSurface PRIVATE crevasseCracks crevasseSurface)
target_compile_options(crackSurface PRIVATE -Wall -Wextra)
