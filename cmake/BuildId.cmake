# Writes OUTPUT, a header defining ISPH_BUILD as `git describe --always --dirty` of SOURCE_DIR
# ("unknown" outside git). Run at every build (libsrc/CMakeLists.txt's ISPHBuildId target);
# the file is rewritten only when the id changes, so an unchanged id recompiles nothing.
execute_process(COMMAND git -C ${SOURCE_DIR} describe --always --dirty
                OUTPUT_VARIABLE id OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT id)
    set(id unknown)
endif()
set(text "// Written by cmake/BuildId.cmake at build time: the commit of the build.\n#pragma once\n#define ISPH_BUILD \"${id}\"\n")
set(old "")
if(EXISTS ${OUTPUT})
    file(READ ${OUTPUT} old)
endif()
if(NOT old STREQUAL text)
    file(WRITE ${OUTPUT} "${text}")
endif()
