# Libraries, in dependency order: core (the error type; everything uses
# it) <- dem (engine) <- analysis <- protocols <- io
# <- fit (the failure-criterion fits) <- report (figures and the page of
# triax-report) <- stage (the glue every stage executable calls). pipeline
# (the pipeline file, store and runner) depends on io only.
add_subdirectory(core)
add_subdirectory(dem)
add_subdirectory(analysis)
add_subdirectory(protocols)
add_subdirectory(io)
add_subdirectory(pipeline)
add_subdirectory(fit)
add_subdirectory(report)
add_subdirectory(stage)
