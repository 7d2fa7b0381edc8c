add_library(aquaJointLoads
    armInverseDynamics.cpp
    jointWork.cpp
)
target_include_directories(aquaJointLoads PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aquaJointLoads PUBLIC aquaEnergetics aquaKinematics aquaLoads)
