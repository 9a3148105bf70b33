foreach (tool IN ITEMS dsm-layout dsm-mesh dsm-suggest dsm-validate)
  add_executable(${tool} ${tool}.cxx)
  target_link_libraries(${tool} PRIVATE DualSheet::Filters DualSheet::Core
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOXML VTK::IOExodus)
  # The programs the tools start (dsm/Isolated.h).
  add_dependencies(${tool} dsm-tetgen dsm-read-surface)
endforeach ()
