# Algorithms that several plugin families share, each a framework-free library of its own
# with its own tests. A plugin links these and the framework's public headers, never another
# plugin's folder (tests/architecture checks it). Every folder here is built, whichever
# plugins are disabled.
add_subdirectory(assignment)
add_subdirectory(geometry)
add_subdirectory(range_image)
add_subdirectory(sample_files)
add_subdirectory(scoring)
add_subdirectory(sim)
