add_subdirectory(so3)
