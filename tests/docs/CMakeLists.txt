# The documents' own tests (label `docs`):
# - docs.links: every relative link in a tracked Markdown file resolves to a file inside the
#   repository, and no tracked file refers to a path outside it.
# - docs.present: no tracked file speaks of the work's history (an issue number, "the lead").
# - docs.quick_commands: every command the documents mark as quick runs as written (exit 0).
#   Markers: a fenced block whose info string is `sh quick` in Markdown, each line a command
#   (a trailing backslash continues it); a `# Quick: COMMAND` comment in a workflow file.
add_test(NAME docs.links COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/links.sh ${PROJECT_SOURCE_DIR})
add_test(NAME docs.present COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/present.sh ${PROJECT_SOURCE_DIR})
add_test(NAME docs.quick_commands
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/quick_commands.sh ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:greenpack> ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scratch)
set_tests_properties(docs.links docs.present PROPERTIES LABELS docs TIMEOUT 60)
set_tests_properties(docs.quick_commands PROPERTIES LABELS docs TIMEOUT 900)
