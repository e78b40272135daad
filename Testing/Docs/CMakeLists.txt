# The documentation (label `docs`): README.md and docs/*.md.
#   PointGI.Docs.Links       every relative link resolves (files, and #anchors to headings)
#   PointGI.Docs.Properties  docs/properties.md against Plugin/Representation/PointGI.xml
# Both scripts take a directory argument (--root, --docs, --xml), so a copy with a
# planted fault can be checked: the PointGI.Mutation.docs-* tests below plant one
# fault each (plant_fault.py) and pass only when the checker fails on it.
find_package(Python3 COMPONENTS Interpreter)
set(_docs_checks
  "Links|broken-link"
  "Links|broken-anchor"
  "Links|broken-image"
  "Properties|property-default"
  "Properties|property-missing"
  "Properties|property-extra")
if (Python3_Interpreter_FOUND)
  add_test(NAME PointGI.Docs.Links
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/check_links.py"
      --root "${PROJECT_SOURCE_DIR}")
  add_test(NAME PointGI.Docs.Properties
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/check_properties.py"
      --docs "${PROJECT_SOURCE_DIR}/docs" --xml "${PROJECT_SOURCE_DIR}/Plugin/Representation/PointGI.xml")
  set_tests_properties(PointGI.Docs.Links PointGI.Docs.Properties PROPERTIES LABELS "docs"
    FAIL_REGULAR_EXPRESSION "FAILED")
  foreach (case IN LISTS _docs_checks)
    string(REPLACE "|" ";" parts "${case}")
    list(GET parts 0 checker)
    list(GET parts 1 fault)
    set(name PointGI.Mutation.docs-${fault}.${checker})
    add_test(NAME ${name}
      COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/plant_fault.py" ${fault}
        --root "${PROJECT_SOURCE_DIR}" --tmp "${POINTGI_TEST_TEMP_DIR}/mutation/docs")
    set_tests_properties(${name} PROPERTIES LABELS "mutation;docs"
      PASS_REGULAR_EXPRESSION "CAUGHT: the planted fault")
  endforeach ()
else ()
  set(_why "SKIPPED: missing dependency: a Python 3 interpreter (find_package(Python3))")
  set(_names PointGI.Docs.Links PointGI.Docs.Properties)
  foreach (case IN LISTS _docs_checks)
    string(REPLACE "|" ";" parts "${case}")
    list(GET parts 0 checker)
    list(GET parts 1 fault)
    list(APPEND _names PointGI.Mutation.docs-${fault}.${checker})
  endforeach ()
  foreach (name IN LISTS _names)
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E echo "${_why}")
    set_tests_properties(${name} PROPERTIES LABELS "docs"
      SKIP_REGULAR_EXPRESSION "SKIPPED: missing dependency")
  endforeach ()
endif ()
