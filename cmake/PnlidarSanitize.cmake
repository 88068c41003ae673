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
