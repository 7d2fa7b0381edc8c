# One folder per executable; each main() is short and calls library code.
foreach(app boxMesh checkPolyMesh convertMeshFormat renumberPolyMesh)
  add_executable(${app} ${app}/${app}.cpp)
  target_link_libraries(${app} PRIVATE aquaMesh)
endforeach()

add_executable(processKinematics processKinematics/processKinematics.cpp)
target_link_libraries(processKinematics PRIVATE aquaKinematics)

add_executable(hydroLoads hydroLoads/hydroLoads.cpp)
target_link_libraries(hydroLoads PRIVATE aquaLoads)

foreach(app computeSkinWeights animateBoundary)
  add_executable(${app} ${app}/${app}.cpp)
  target_link_libraries(${app} PRIVATE aquaSkinning)
endforeach()

foreach(app makeMannequin scanToMesh)
  add_executable(${app} ${app}/${app}.cpp)
  target_link_libraries(${app} PRIVATE aquaMeshing)
endforeach()

add_executable(inverseDynamics inverseDynamics/inverseDynamics.cpp)
target_link_libraries(inverseDynamics PRIVATE aquaJointLoads)

add_executable(jointWork jointWork/jointWork.cpp)
target_link_libraries(jointWork PRIVATE aquaJointLoads)

foreach(app decomposeCase reconstructCase)
  add_executable(${app} ${app}/${app}.cpp)
  target_link_libraries(${app} PRIVATE aquaParallel)
endforeach()

add_executable(mapCaseFields mapCaseFields/mapCaseFields.cpp)
target_link_libraries(mapCaseFields PRIVATE aquaSkinning)
