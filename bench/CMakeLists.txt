add_subdirectory(so3)
add_subdirectory(frames)
