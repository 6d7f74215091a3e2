# Libraries, in dependency order: core (the error type, hashing, tables,
# processes; everything uses it) <- dem (engine) <- analysis <- protocols;
# io_files (artifacts, config, text: no physics) <- io (states in files,
# with dem); io_files <- fit (the failure-criterion fits) <- report (figures
# and the page of triax-report); everything <- stage (the glue every stage
# executable calls). pipeline (the pipeline file, store and runner) depends
# on core and io_files only.
add_subdirectory(core)
add_subdirectory(dem)
add_subdirectory(analysis)
add_subdirectory(protocols)
add_subdirectory(io)
add_subdirectory(pipeline)
add_subdirectory(fit)
add_subdirectory(report)
add_subdirectory(stage)

# The triax libraries each library links, directly or through others
# (PUBLIC and PRIVATE alike: a static library's private dependencies are
# linked into whatever links it). structure_test holds these to the
# direction of dependencies at link level, as it holds the includes.
set(TRIAX_LIBRARIES triax_core triax_dem triax_analysis triax_protocols triax_io_files triax_io
                    triax_pipeline triax_fit triax_report triax_stage)
set(closure_text "")
foreach(library IN LISTS TRIAX_LIBRARIES)
  set(reached "")
  set(todo ${library})
  while(todo)
    list(POP_FRONT todo current)
    get_target_property(links ${current} LINK_LIBRARIES)
    if(NOT links)
      continue()
    endif()
    foreach(link IN LISTS links)
      if(link MATCHES "^triax_" AND NOT link IN_LIST reached)
        list(APPEND reached ${link})
        list(APPEND todo ${link})
      endif()
    endforeach()
  endwhile()
  list(SORT reached)
  list(JOIN reached " " reached_text)
  string(APPEND closure_text "${library}: ${reached_text}\n")
endforeach()
file(WRITE ${CMAKE_BINARY_DIR}/link_closure.txt "${closure_text}")
