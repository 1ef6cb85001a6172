tyrelab_add_plugin(soil
  SOURCES SoilPlugin.cpp SoilEngines.cpp SoilMaterial.cpp QuasiStatic.cpp ConfinedCompression.cpp PlateSinkage.cpp ShearBox.cpp ShearBoxFe.cpp ShearBoxSph.cpp MethodKeys.cpp SoilIdentify.cpp BlockEigen.cpp)
