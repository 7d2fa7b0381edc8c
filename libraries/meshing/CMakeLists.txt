# Volume and surface meshing with CGAL: the only library that includes CGAL's meshing
# headers, each in one translation unit (meshImplicitSurface.cpp: Surface_mesher;
# tetMeshBoxMinusBody.cpp: Mesh_3; triMesh2D.cpp: Delaunay_mesher_2), since they compile slowly.
find_package(CGAL REQUIRED)

add_library(aquaMeshing
    improveNonOrthogonality.cpp
    scanToMesh.cpp
    scanToMesh2D.cpp
)
aqua_cgal_sources(aquaMeshing meshImplicitSurface.cpp tetMeshBoxMinusBody.cpp triMesh2D.cpp)
target_include_directories(aquaMeshing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aquaMeshing PUBLIC aquaSurface aquaMesh PRIVATE CGAL::CGAL)
