add_library(aquaLoads
    functionObjects.cpp
    hydroLoads.cpp
    hydroLoadsTable.cpp
    patchForces.cpp
)
target_include_directories(aquaLoads PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aquaLoads PUBLIC aquaFiniteVolume aquaKinematics)
