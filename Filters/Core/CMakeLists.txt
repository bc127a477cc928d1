set(classes
  vtkAnalyticMetricFilter
  vtkCavityRemeshFilter
  vtkMeditReader
  vtkMeditWriter
  vtkDistributedComponentCorrection
  vtkInterfaceExtractionFilter
  vtkMeshPartitionFilter
  vtkMetricConformityFilter
  vtkMetricWorkFilter
  vtkParaAdaptExchange
  vtkParaAdaptMeshConverter
  vtkParaAdaptSeams
  vtkParallelAdaptFilter
  vtkSolutionMetricFilter)

vtk_module_add_module(ParaAdapt::FiltersCore
  CLASSES ${classes}
  PRIVATE_HEADERS vtkParaAdaptStepTimer.h)
vtk_module_link(ParaAdapt::FiltersCore PRIVATE ParaAdaptKernel)
