add_subdirectory(vbi)
