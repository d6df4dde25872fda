# The Python package `afsmc` (pybind11, Debian's pybind11-dev): the extension afsmc/_afsmc and the
# package's Python files, both in build/python/afsmc/, so that PYTHONPATH=build/python (or the
# project's virtual environment .venv/ that scripts/setup.sh makes) imports afsmc; pyproject.toml
# and setup.py package the same as a wheel.
# Built for /usr/bin/python3 unless -DPython_EXECUTABLE says otherwise (the machine's default
# python3 may be another interpreter).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG REQUIRED)

set(package_dir ${PROJECT_BINARY_DIR}/python/afsmc)
pybind11_add_module(afsmc_python MODULE NO_EXTRAS src/afsmc_module.cpp)
set_target_properties(afsmc_python PROPERTIES OUTPUT_NAME _afsmc LIBRARY_OUTPUT_DIRECTORY ${package_dir}
                                              CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(afsmc_python PRIVATE afsmc::io afsmc_build_flags)
target_compile_definitions(afsmc_python PRIVATE AFSMC_VERSION="${PROJECT_VERSION}")

# What the extension was built for, read by the package when the extension does not load.
configure_file(afsmc/_build.py.in ${package_dir}/_build.py @ONLY)

# The package's Python files, copied next to the extension at every build.
file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/afsmc/*.py ${CMAKE_CURRENT_SOURCE_DIR}/afsmc/*.pyi
     ${CMAKE_CURRENT_SOURCE_DIR}/afsmc/py.typed)
set(copied "")
foreach(f ${package_files})
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${package_dir}/${name} COMMAND ${CMAKE_COMMAND} -E copy ${f} ${package_dir}/${name}
                     DEPENDS ${f} COMMENT "python/afsmc/${name}")
  list(APPEND copied ${package_dir}/${name})
endforeach()
add_custom_target(afsmc_python_files ALL DEPENDS ${copied})
add_dependencies(afsmc_python afsmc_python_files)

if(AFSMC_BUILD_TESTS)
  set(env "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "AFSMC_CLI=$<TARGET_FILE:afsmc>"
          "AFSMC_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "MPLBACKEND=Agg" "PYTHONDONTWRITEBYTECODE=1")
  add_test(NAME python.pytest
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.pytest PROPERTIES ENVIRONMENT "${env}")
  add_test(NAME python.wheel COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/wheel.sh ${PROJECT_SOURCE_DIR}
                                     ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/wheel)
  file(GLOB python_examples CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/python/*.py)
  foreach(example ${python_examples})
    get_filename_component(name ${example} NAME_WE)
    add_test(NAME python.example.${name}
             COMMAND ${Python_EXECUTABLE} ${example} --out ${CMAKE_CURRENT_BINARY_DIR}/examples/${name})
    set_tests_properties(python.example.${name} PROPERTIES ENVIRONMENT "${env}")
  endforeach()
endif()
