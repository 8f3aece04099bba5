# Writes a man page as plain UTF-8 text (no overstrike bold or underline, no colour), for
# systems without a man reader: cmake -DGROFF=groff -DPAGE=shrt.1 -DOUT=shrt.txt -P this.
# The width is fixed so that the text does not depend on the terminal of whoever builds,
# with no hyphenation (words stay searchable) and no warning for a line too long to break.
cmake_minimum_required(VERSION 3.25)
execute_process(COMMAND ${GROFF} -man -Tutf8 -P-cbou -rLL=78n -rHY=0 -Wbreak ${PAGE}
                OUTPUT_FILE ${OUT} ERROR_VARIABLE errors RESULT_VARIABLE status)
if(NOT status EQUAL 0 OR errors)
  file(REMOVE ${OUT})
  message(FATAL_ERROR "groff could not format ${PAGE}: ${status} ${errors}")
endif()
