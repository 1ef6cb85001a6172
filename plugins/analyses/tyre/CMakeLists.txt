add_library(tyrelab_tyre_lib STATIC
  TyreSize.cpp TyreShape.cpp TyreContour.cpp TyreMesh.cpp TyreParts.cpp TyreMeshSource.cpp TyreInspection.cpp
  TyreBuild.cpp TyreTest.cpp TyreInflation.cpp TyreLoadDeflection.cpp)
set_target_properties(tyrelab_tyre_lib PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(tyrelab_tyre_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tyrelab_tyre_lib PUBLIC tyrelab_core)
tyrelab_add_plugin(tyre SOURCES TyrePlugin.cpp LIBRARIES tyrelab_tyre_lib)
