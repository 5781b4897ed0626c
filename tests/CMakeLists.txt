find_package(Catch2 2 REQUIRED)
include(Catch)
# Tests read the shared data from here; STARLING_SHARED_DIR points at ../shared by default.
set(STARLING_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "the shared data folder")
