# catalog: the SQLite catalogue (row types, writer, reader, row codec). The
# only module that includes <sqlite3.h>. Uses engine for the summary a row
# stores and for reading a stored row's legs back into a mechanism;
# pocsynth_catalog knows nothing of enumerate (the enumeration sink at the
# end of this file is its own target).

# schema/catalogue.sql is embedded as a string constant, so the program and
# the documentation read one file; editing it re-runs the configure step.
file(READ ${PROJECT_SOURCE_DIR}/schema/catalogue.sql POCSYNTH_SCHEMA_SQL)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/schema/catalogue.sql)
configure_file(schema_sql.h.in
  ${CMAKE_CURRENT_BINARY_DIR}/generated/catalog/schema_sql.h @ONLY)

add_library(pocsynth_catalog
  sqlite_error.cc
  database.cc
  statement.cc
  transaction.cc
  schema.cc
  catalogue_rows.cc
  motion_label.cc
  row_codec.cc
  notation.cc
  catalogue_writer.cc
  catalogue_reader.cc
  entry_mechanism.cc
)
target_include_directories(pocsynth_catalog
  PUBLIC ${PROJECT_SOURCE_DIR}
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_features(pocsynth_catalog PUBLIC cxx_std_20)
# Public headers use engine's error, topology, closed-leg and mechanism
# headers (Error, ArrangementPreset, MotionLabel, ClosedLeg, Mechanism);
# <sqlite3.h> stays inside the .cc files.
target_link_libraries(pocsynth_catalog
  PUBLIC pocsynth_engine
  PRIVATE SQLite::SQLite3 pocsynth_warnings)

# The enumeration's writer stage (enumeration_sink): enumerate's pipeline
# writing a catalogue. A target of its own so that pocsynth_catalog stays
# free of enumerate and enumerate free of SQLite; only the program links it.
add_library(pocsynth_catalog_sink enumeration_sink.cc)
target_link_libraries(pocsynth_catalog_sink
  PUBLIC pocsynth_catalog pocsynth_enumerate
  PRIVATE nlohmann_json::nlohmann_json pocsynth_warnings)
