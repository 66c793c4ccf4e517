# The Python module harmonid: the extension harmonid._harmonid (harmonid.cpp) in the package
# harmonid/, built into build/python (import it with PYTHONPATH=build/python) and installed
# into Python's site directory under the install prefix (HARMONID_INSTALL_PYTHONDIR).
pybind11_add_module(harmonid_python MODULE harmonid.cpp)
set_target_properties(harmonid_python PROPERTIES OUTPUT_NAME _harmonid
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/harmonid)
harmonid_warnings(harmonid_python)
# pybind11 hides its own symbols by their namespace; the module's code keeps the default
# visibility, as the layers' libraries have it. Hidden, the module's instances of GiNaC's
# inline and template entities (type information, class registrations) would become copies
# of its own that the layers' code in the module binds to instead of libginac's, and the
# analysis of every model comes out empty.
set_target_properties(harmonid_python PROPERTIES CXX_VISIBILITY_PRESET default VISIBILITY_INLINES_HIDDEN OFF)
if(HARMONID_STATIC_LINKED)
  # The layers' libraries name the static archives of GiNaC, CLN, GMP and yaml-cpp, which are
  # not position-independent and cannot go into a shared object: the module links the
  # layers' (position-independent) libraries themselves with the shared libraries.
  target_include_directories(harmonid_python PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(harmonid_python PRIVATE
    $<TARGET_FILE:harmonid_reports> $<TARGET_FILE:harmonid_numeric> $<TARGET_FILE:harmonid_symbolic>
    PkgConfig::GINAC PkgConfig::CLN yaml-cpp Eigen3::Eigen nlohmann_json::nlohmann_json harmonid_fmt)
  add_dependencies(harmonid_python harmonid_reports harmonid_numeric harmonid_symbolic)
else()
  target_link_libraries(harmonid_python PRIVATE harmonid::reports harmonid_fmt)
endif()
# The layers' symbols stay inside the module.
target_link_options(harmonid_python PRIVATE -Wl,--exclude-libs,ALL)

# Where the package is installed, relative to the prefix: the active virtual environment's
# site-packages, or the dist-packages of Debian's python3 (found under /usr and /usr/local).
if(NOT DEFINED HARMONID_INSTALL_PYTHONDIR)
  execute_process(
    COMMAND ${Python3_EXECUTABLE} -c "import os, sys, sysconfig
v = '%d.%d' % sys.version_info[:2]
if sys.prefix != sys.base_prefix:
    print(os.path.relpath(sysconfig.get_path('platlib'), sys.prefix))
elif 'deb_system' in sysconfig.get_scheme_names():
    print('lib/python%s/dist-packages' % v)
else:
    print(os.path.relpath(sysconfig.get_path('platlib', 'posix_prefix'), sys.prefix))"
    OUTPUT_VARIABLE HARMONID_PYTHONDIR_FOUND OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
  set(HARMONID_INSTALL_PYTHONDIR ${HARMONID_PYTHONDIR_FOUND} CACHE STRING
      "Where the Python package harmonid is installed (relative: under the prefix)")
endif()

# _config.py says where the shipped models are: the source tree's in the build tree, the
# installation's share/harmonid/models (relative to the package) once installed.
set(HARMONID_PY_PACKAGE ${HARMONID_INSTALL_PYTHONDIR}/harmonid)
if(IS_ABSOLUTE ${HARMONID_PY_PACKAGE})
  set(HARMONID_PY_MODELS "${CMAKE_INSTALL_PREFIX}/${HARMONID_INSTALL_MODELS_DIR}")
else()
  file(RELATIVE_PATH HARMONID_PY_MODELS /prefix/${HARMONID_PY_PACKAGE} /prefix/${HARMONID_INSTALL_MODELS_DIR})
endif()
configure_file(harmonid/__init__.py ${CMAKE_CURRENT_BINARY_DIR}/harmonid/__init__.py COPYONLY)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/harmonid/_config.py
     CONTENT "# Where harmonid.models_directory() looks for the shipped models (the build tree's).\nMODELS_DIRS = [\"${HARMONID_MODELS_DIR}\"]\n")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/install/_config.py
     CONTENT "# Where harmonid.models_directory() looks for the shipped models, relative to the package.\nMODELS_DIRS = [\"${HARMONID_PY_MODELS}\"]\n")
install(TARGETS harmonid_python LIBRARY DESTINATION ${HARMONID_PY_PACKAGE})
install(FILES harmonid/__init__.py ${CMAKE_CURRENT_BINARY_DIR}/install/_config.py DESTINATION ${HARMONID_PY_PACKAGE})

if(HARMONID_TESTS)
  set(HARMONID_PY_ENV "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}" "PYTHONDONTWRITEBYTECODE=1" "MPLBACKEND=Agg"
                      "HARMONID_EXE=$<TARGET_FILE:harmonid>" "HARMONID_SOURCE=${PROJECT_SOURCE_DIR}")
  add_test(NAME python.pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.pytest PROPERTIES ENVIRONMENT "${HARMONID_PY_ENV}" TIMEOUT 900 COST 10)
  # The example notebooks run from top to bottom without an error, in a kernel of this
  # Python: a kernel spec of our own (JUPYTER_PATH comes before the user's and the system's).
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/jupyter/kernels/python3/kernel.json
       CONTENT "{\"argv\": [\"${Python3_EXECUTABLE}\", \"-m\", \"ipykernel_launcher\", \"-f\", \"{connection_file}\"],
 \"display_name\": \"Python 3\", \"language\": \"python\"}\n")
  add_test(NAME python.notebooks
           COMMAND ${Python3_EXECUTABLE} -m nbconvert --to notebook --execute
                   --ExecutePreprocessor.timeout=300 --ExecutePreprocessor.kernel_name=python3
                   --output-dir ${CMAKE_CURRENT_BINARY_DIR}/notebooks
                   ${PROJECT_SOURCE_DIR}/examples/seed-paper.ipynb ${PROJECT_SOURCE_DIR}/examples/new-stand.ipynb)
  set_tests_properties(python.notebooks PROPERTIES TIMEOUT 600 COST 10 ENVIRONMENT
                       "${HARMONID_PY_ENV};JUPYTER_PATH=${CMAKE_CURRENT_BINARY_DIR}/jupyter;PYDEVD_DISABLE_FILE_VALIDATION=1")
endif()
