# Triangulated surfaces: reading (assimp), repair (CGAL Polygon Mesh Processing, in
# repairSurface.cpp only), mass properties and the split into body segments.
find_package(CGAL REQUIRED)
find_package(assimp REQUIRED)

add_library(aquaSurface
    bodySegments.cpp
    mannequin.cpp
    massProperties.cpp
    readSurface.cpp
    triSurface.cpp
)
aqua_cgal_sources(aquaSurface repairSurface.cpp)
target_include_directories(aquaSurface PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aquaSurface PUBLIC aquaKinematics PRIVATE CGAL::CGAL assimp::assimp)
