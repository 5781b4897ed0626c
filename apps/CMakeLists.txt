add_subdirectory(starling)
