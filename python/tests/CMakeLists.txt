# The Python tests, through ctest: each test_*.py file one pytest run (labels python), with the module
# from build/python (a file whose tests all skip, pytest's return code 5, is reported skipped);
# python.peer_suite runs pycapacity's own tests against capkit
# (run_peer_tests.py; skipped, return code 77, without ../shared).
file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
set(python_env PYTHONPATH=${PROJECT_BINARY_DIR}/python MPLBACKEND=Agg PYTHONDONTWRITEBYTECODE=1
    CAPKIT_SOURCE_DIR=${PROJECT_SOURCE_DIR} CAPKIT_CLI=$<TARGET_FILE:capkit_cli> CAPKIT_BUILD_DIR=${PROJECT_BINARY_DIR}
    CAPKIT_PYTHON_INSTALL_DIR=${CAPKIT_PYTHON_INSTALL_DIR} CMAKE_COMMAND=${CMAKE_COMMAND})
foreach(test_file ${python_tests})
  get_filename_component(name ${test_file} NAME_WE)
  string(REGEX REPLACE "^test_" "" name ${name})
  add_test(NAME python.${name} COMMAND ${CAPKIT_PYTHON} -m pytest -q -p no:cacheprovider ${test_file})
  set_tests_properties(python.${name} PROPERTIES ENVIRONMENT "${python_env}" LABELS python TIMEOUT 300
                       SKIP_RETURN_CODE 5)
endforeach()
add_test(NAME python.peer_suite COMMAND ${CAPKIT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_peer_tests.py)
set_tests_properties(python.peer_suite PROPERTIES ENVIRONMENT "${python_env}" LABELS python TIMEOUT 300
                     SKIP_RETURN_CODE 77)
# python.pip_install: the README's `pip install --no-build-isolation .` and `pip wheel` from a clean
# clone into temporary venvs (pip_install_check.py): a whole build of the project, minutes on 2 cores
# (label pip: `ctest -LE pip` leaves it out; skipped without git).
add_test(NAME python.pip_install COMMAND ${CAPKIT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/pip_install_check.py)
set_tests_properties(python.pip_install PROPERTIES ENVIRONMENT "${python_env}" LABELS "python;pip" TIMEOUT 3600
                     SKIP_RETURN_CODE 77)
