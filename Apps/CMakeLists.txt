add_executable(dsm-layout dsm-layout.cxx)
target_link_libraries(dsm-layout PRIVATE DualSheet::Filters DualSheet::Core
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOXML)
