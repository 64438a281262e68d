add_executable(crackPersistence main.cpp)
target_link_libraries(crackPersistence PRIVATE crevasseTracking crevasseSurface)
target_compile_options(crackPersistence PRIVATE -Wall -Wextra)
