find_package(Eigen3 REQUIRED NO_MODULE)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)

add_library(aquaSkinning
    animateBoundary.cpp
    blend.cpp
    boneWeights.cpp
    computeSkinWeights.cpp
    cotangentLaplacian.cpp
    diffuseWeights.cpp
    dualQuaternion.cpp
    harmonicWeights.cpp
    motionFiles.cpp
    skinnedMeshMotion.cpp
    skinnedMotion.cpp
    settingsChecks.cpp
    skinWeights.cpp
)
target_include_directories(aquaSkinning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(aquaSkinning PUBLIC aquaMesh aquaFiniteVolume aquaKinematics Eigen3::Eigen ${CHOLMOD_LIBRARY})
