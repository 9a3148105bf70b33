foreach (tool IN ITEMS dsm-layout dsm-mesh dsm-validate)
  add_executable(${tool} ${tool}.cxx)
  target_link_libraries(${tool} PRIVATE DualSheet::Filters DualSheet::Core
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOXML VTK::IOExodus)
endforeach ()
