# The documentation (label `docs`): README.md and docs/*.md.
#   PointGI.Docs.Links       every relative link resolves (files, and #anchors to headings)
#   PointGI.Docs.Properties  docs/properties.md against Plugin/Representation/PointGI.xml
# Both scripts take a directory argument (--root, --docs), so a copy with a planted
# fault can be checked; the mutation tests below do that.
find_package(Python3 COMPONENTS Interpreter)
if (Python3_Interpreter_FOUND)
  add_test(NAME PointGI.Docs.Links
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/check_links.py"
      --root "${PROJECT_SOURCE_DIR}")
  add_test(NAME PointGI.Docs.Properties
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/check_properties.py"
      --docs "${PROJECT_SOURCE_DIR}/docs" --xml "${PROJECT_SOURCE_DIR}/Plugin/Representation/PointGI.xml")
  set_tests_properties(PointGI.Docs.Links PointGI.Docs.Properties PROPERTIES LABELS "docs"
    FAIL_REGULAR_EXPRESSION "FAILED")
else ()
  foreach (t IN ITEMS Links Properties)
    add_test(NAME PointGI.Docs.${t}
      COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: missing dependency: a Python 3 interpreter (find_package(Python3))")
    set_tests_properties(PointGI.Docs.${t} PROPERTIES LABELS "docs"
      SKIP_REGULAR_EXPRESSION "SKIPPED: missing dependency")
  endforeach ()
endif ()
