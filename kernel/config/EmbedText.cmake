# SPDX-License-Identifier: MIT
# cmake -DINPUT=f -DOUTPUT=f.cpp -DSYMBOL=name -P EmbedText.cmake : a text file as a C string.
file(READ "${INPUT}" content)
file(WRITE "${OUTPUT}.tmp"
  "// Generated from ${INPUT}; do not edit.\n"
  "extern const char ${SYMBOL}[];\n"
  "const char ${SYMBOL}[] = R\"granula_text(${content})granula_text\";\n")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
