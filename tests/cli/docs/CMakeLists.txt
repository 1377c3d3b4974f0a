# Every command the README and docs/*.md mark runnable (docs/runnable-docs.md), run on this
# build: the documentation and the program cannot drift apart unnoticed.
add_test(NAME cli_docs_commands
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_doc_commands.py
                 $<TARGET_FILE:hic-sim> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_docs_commands PROPERTIES LABELS cli TIMEOUT 900)
