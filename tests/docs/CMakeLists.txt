# The documentation's links: every relative link in every tracked .md resolves (check_links.sh).
add_test(NAME Docs.EveryRelativeLinkResolves COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_links.sh ${PROJECT_SOURCE_DIR})
