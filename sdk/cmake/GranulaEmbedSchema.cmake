# SPDX-License-Identifier: MIT
# cmake -DINPUT=schema.json -DOUTPUT=file.cpp -P GranulaEmbedSchema.cmake
# Writes the schema as a C string; the delimiter cannot occur in JSON text.
file(READ "${INPUT}" content)
file(WRITE "${OUTPUT}.tmp"
  "// Generated from ${INPUT}; do not edit.\n"
  "extern \"C\" const char granula_plugin_schema_json[];\n"
  "extern \"C\" const char granula_plugin_schema_json[] = R\"granula_schema(${content})granula_schema\";\n")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
