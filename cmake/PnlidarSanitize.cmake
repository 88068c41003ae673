# -DPNLIDAR_SANITIZE=address,undefined (or thread): every target of the tree is built with
# those sanitizers, frame pointers kept for readable reports; `tools/test.sh --sanitize` builds
# such a tree in build-sanitize/ and runs the suite. ASan and TSan exclude each other.
set(PNLIDAR_SANITIZE "" CACHE STRING "Sanitizers for the whole build: address,undefined or thread (empty: none)")
if(PNLIDAR_SANITIZE)
  string(REPLACE "," ";" _sanitizers "${PNLIDAR_SANITIZE}")
  foreach(_s IN LISTS _sanitizers)
    if(NOT _s MATCHES "^(address|undefined|thread|leak)$")
      message(FATAL_ERROR "PNLIDAR_SANITIZE: '${_s}' is not one of address, undefined, thread, leak")
    endif()
  endforeach()
  if("address" IN_LIST _sanitizers AND "thread" IN_LIST _sanitizers)
    message(FATAL_ERROR "PNLIDAR_SANITIZE: address and thread cannot be combined")
  endif()
  set(_flags "-fsanitize=${PNLIDAR_SANITIZE}" -fno-omit-frame-pointer)
  if("undefined" IN_LIST _sanitizers)
    list(APPEND _flags -fno-sanitize-recover=undefined)  # a UB report fails the test
  endif()
  add_compile_options(${_flags})
  add_link_options(${_flags})
  message(STATUS "pnlidar: sanitizers ${PNLIDAR_SANITIZE}")
endif()

# Shared libraries are linked with -z defs (a missing dependency fails at link time, not at
# dlopen), except under clang's sanitizers: clang puts the sanitizer runtime into the
# executable only, so a library's references to it resolve when it is loaded.
set(PNLIDAR_LINK_NO_UNDEFINED "LINKER:-z,defs")
if(PNLIDAR_SANITIZE AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(PNLIDAR_LINK_NO_UNDEFINED "")
endif()

# Sanitized programs run several times slower (TSan most, about 2x to 15x here): the time
# limits the suite sets on its own tests grow with them. Called at the end of each folder
# that sets a TIMEOUT (gtest tests use ctest's --timeout).
set(PNLIDAR_TEST_TIME_FACTOR 1)
if(PNLIDAR_SANITIZE)
  set(PNLIDAR_TEST_TIME_FACTOR 5)
endif()
function(pnlidar_scale_test_timeouts)
  if(PNLIDAR_TEST_TIME_FACTOR EQUAL 1)
    return()
  endif()
  get_property(_tests DIRECTORY PROPERTY TESTS)
  foreach(_t IN LISTS _tests)
    get_test_property(${_t} TIMEOUT _timeout)
    if(_timeout)
      math(EXPR _timeout "${_timeout} * ${PNLIDAR_TEST_TIME_FACTOR}")
      set_tests_properties(${_t} PROPERTIES TIMEOUT ${_timeout})
    endif()
  endforeach()
endfunction()
