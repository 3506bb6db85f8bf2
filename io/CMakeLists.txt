# io reads decks (core only) and writes results; the result writers know the solvers' result types.
add_library(trestle_io SHARED csv_writer.cpp deck_reader.cpp recorders.cpp result_files.cpp schema_doc.cpp source_text.cpp
  transient_setup.cpp)
add_library(trestle::io ALIAS trestle_io)
target_link_libraries(trestle_io PUBLIC trestle::core trestle::solvers PRIVATE pugixml::pugixml trestle_warnings)
