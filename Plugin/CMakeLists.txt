paraview_add_plugin(ParaAdapt
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES ParaAdapt::FiltersCore
  MODULE_FILES "${PROJECT_SOURCE_DIR}/Filters/Core/vtk.module"
  SERVER_MANAGER_XML
    ParaAdaptMetric.xml
    ParaAdaptMedit.xml
    ParaAdaptPartition.xml
    ParaAdaptRemesh.xml
    ParaAdaptParallel.xml)
