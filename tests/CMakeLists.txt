find_package(GTest REQUIRED)
include(GoogleTest)

# Test data in the source tree, and the OpenFOAM wrapper (tests that need OpenFOAM skip
# themselves, saying so, when it is not installed).
set(AQUA_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR})
set(AQUA_OPENFOAM ${CMAKE_SOURCE_DIR}/etc/openfoam)

function(aqua_test_suite name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${AQUA_TEST_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    AQUA_TEST_DATA="${AQUA_TEST_DATA}" AQUA_OPENFOAM="${AQUA_OPENFOAM}"
    AQUA_BIN_DIR="${AQUA_BIN_DIR}" AQUA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

set(AQUA_TEST_LIBS aquaCore)
aqua_test_suite(coreTests
  core/atomicWrite.cpp
  core/dictionary.cpp
  core/argList.cpp
  core/time.cpp
)

set(AQUA_TEST_LIBS aquaMesh aquaMeshing aquaFiniteVolume aquaSkinning)
aqua_test_suite(meshTests
  mesh/cellLocator.cpp
  mesh/polyMesh.cpp
  mesh/thinCells.cpp
  core/badInput.cpp
)

set(AQUA_TEST_LIBS aquaFiniteVolume)
aqua_test_suite(finiteVolumeTests
  finiteVolume/linearSolvers.cpp
  finiteVolume/mapFields.cpp
  finiteVolume/pisoSolver.cpp
  finiteVolume/boundaryConditions.cpp
  finiteVolume/ghiaCavity.cpp
  finiteVolume/convergence.cpp
  finiteVolume/schemes.cpp
  finiteVolume/movingMesh.cpp
)
find_package(Eigen3 REQUIRED NO_MODULE)
target_link_libraries(finiteVolumeTests PRIVATE Eigen3::Eigen)
add_dependencies(finiteVolumeTests mapCaseFields)

# BoomerAMG in its own program with its own main: hypre starts MPI, which main() ends. Under
# the sanitizers without LeakSanitizer: OpenMPI's plugins keep allocations from MPI_Init to
# exit (tests/parallel/parallelRunHelpers.hpp).
add_executable(boomerAMGTests finiteVolume/boomerAMG.cpp)
target_link_libraries(boomerAMGTests PRIVATE GTest::gtest aquaFiniteVolume Eigen3::Eigen)
target_include_directories(boomerAMGTests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/finiteVolume)
set_target_properties(boomerAMGTests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
gtest_discover_tests(boomerAMGTests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")

set(AQUA_TEST_LIBS aquaDynamics)
aqua_test_suite(dynamicsTests
  dynamics/actionMatrix.cpp
  dynamics/inverseDynamics.cpp
  dynamics/jointCoordinateSystem.cpp
  dynamics/newtonEuler.cpp
  dynamics/pseudoInertia.cpp
  dynamics/segmentInertialParameters.cpp
  dynamics/velocityMatrix.cpp
)

# Alone in its program: it replaces the global operator new to count allocations.
aqua_test_suite(dynamicsAllocationTests
  dynamics/noAllocation.cpp
)

set(AQUA_TEST_LIBS aquaEnergetics)
aqua_test_suite(energeticsTests
  energetics/cycles.cpp
  energetics/jointPower.cpp
  energetics/momentVelocityAngle.cpp
  energetics/powerBalance.cpp
  energetics/segmentEnergy.cpp
  energetics/work.cpp
)

# Alone in its program: it replaces the global operator new to count allocations.
aqua_test_suite(energeticsAllocationTests
  energetics/noAllocation.cpp
)

set(AQUA_TEST_LIBS aquaKinematics)
aqua_test_suite(kinematicsTests
  kinematics/butterworthFilter.cpp
  kinematics/c3dCodec.cpp
  kinematics/cubicSpline.cpp
  kinematics/eulerZXY.cpp
  kinematics/fillGaps.cpp
  kinematics/glenohumeralRegression.cpp
  kinematics/homogeneousMatrix.cpp
  kinematics/jointAnglesMotion.cpp
  kinematics/markerKinematics.cpp
  kinematics/poseDerivatives.cpp
  kinematics/processKinematics.cpp
  kinematics/readC3d.cpp
  kinematics/readKinematicsTables.cpp
  kinematics/readQualisysTsv.cpp
  kinematics/readTrc.cpp
  kinematics/scaptionMotion.cpp
  kinematics/scullingMotion.cpp
  kinematics/segmentFrames.cpp
  kinematics/sphereFit.cpp
  kinematics/synthesizeMarkers.cpp
  kinematics/writeC3d.cpp
  kinematics/writeTrc.cpp
)
add_dependencies(kinematicsTests processKinematics makeMannequin)

# Whole applications killed, starved of disk and of memory, and run on bad input
# (tests/badInput/catalogueApplications).
set(AQUA_TEST_LIBS aquaMesh aquaSkinning aquaJointLoads aquaSurface)
aqua_test_suite(reliabilityTests
  reliability/applicationBadInput.cpp
  reliability/interruptedRuns.cpp
  reliability/postProcessingRuns.cpp
)
add_dependencies(reliabilityTests pisoFoamLike boxMesh makeMannequin scanToMesh computeSkinWeights processKinematics
                 animateBoundary hydroLoads inverseDynamics jointWork)

# Fuzz targets: replayed on their corpus plus mutations in the test suite; libFuzzer builds
# with -DAQUA_FUZZ=ON (tests/fuzz/run).
add_subdirectory(fuzz)

set(AQUA_TEST_LIBS aquaLoads)
aqua_test_suite(loadsTests
  loads/hydroLoads.cpp
)
add_dependencies(loadsTests hydroLoads pisoFoamLike)

set(AQUA_TEST_LIBS aquaSkinning)
aqua_test_suite(skinningTests
  skinning/animateBoundary.cpp
  skinning/blend.cpp
  skinning/boneWeights.cpp
  skinning/computeSkinWeights.cpp
  skinning/cotangentLaplacian.cpp
  skinning/dualQuaternion.cpp
  skinning/skinnedMotion.cpp
)

set(AQUA_TEST_LIBS aquaSurface)
aqua_test_suite(surfaceTests
  surface/massProperties.cpp
  surface/repairSurface.cpp
)

set(AQUA_TEST_LIBS aquaMeshing)
aqua_test_suite(meshingTests
  meshing/improveNonOrthogonality.cpp
  meshing/mannequin.cpp
  meshing/scanToMesh.cpp
  meshing/scanToMesh2D.cpp
)

set(AQUA_TEST_LIBS aquaJointLoads)
aqua_test_suite(jointLoadsTests
  jointLoads/armInverseDynamics.cpp
  jointLoads/jointWork.cpp
)
add_dependencies(jointLoadsTests processKinematics inverseDynamics jointWork)

# The tutorials end to end on their tiny cases (Allrun -tiny): the swimming ones and the sphere
set(AQUA_TEST_LIBS aquaJointLoads aquaMesh)
aqua_test_suite(tutorialTests
  tutorials/scaption.cpp
  tutorials/sculling.cpp
  tutorials/sphereGalilean.cpp
)
add_dependencies(tutorialTests makeMannequin scanToMesh computeSkinWeights processKinematics animateBoundary
                 pisoFoamLike inverseDynamics jointWork decomposeCase reconstructCase checkPolyMesh)
find_package(MPI REQUIRED COMPONENTS CXX)
target_compile_definitions(tutorialTests PRIVATE AQUA_MPIEXEC="${MPIEXEC_EXECUTABLE}")

set(AQUA_TEST_LIBS aquaParallel)
aqua_test_suite(parallelTests
  parallel/decomposeCase.cpp
)
add_dependencies(parallelTests checkPolyMesh decomposeCase reconstructCase)

# mpirun -np N pisoFoamLike -parallel against the serial run (OpenMPI as root: .ci/run sets
# OMPI_ALLOW_RUN_AS_ROOT; the tests pass --oversubscribe)
set(AQUA_TEST_LIBS aquaMesh aquaSkinning)
aqua_test_suite(parallelRunTests
  parallel/parallelRun.cpp
  parallel/parallelMovingMesh.cpp
)
target_compile_definitions(parallelRunTests PRIVATE AQUA_MPIEXEC="${MPIEXEC_EXECUTABLE}")
add_dependencies(parallelRunTests pisoFoamLike decomposeCase reconstructCase scanToMesh)
