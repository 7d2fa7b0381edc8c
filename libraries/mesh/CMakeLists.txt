add_library(aquaMesh
    boxMesh.cpp
    boxMeshDict.cpp
    caseFormat.cpp
    cellLocator.cpp
    fieldFile.cpp
    meshCheck.cpp
    polyMesh.cpp
    renumber.cpp
    tetMesh.cpp
    thinCells.cpp
)
target_include_directories(aquaMesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aquaMesh PUBLIC aquaCore)
