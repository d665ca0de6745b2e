# Copies every shared library the FMU binary needs, other than the base system's, next to it
# (its binaries/<platform>/ folder), so the FMU runs where the project's dev packages are not installed.
# The binary's run path is $ORIGIN (DT_RPATH, which also applies to the bundled libraries'
# own dependencies).
#
# With -DDOC=<documentation folder> it also writes DOC/licenses/: the entry point license.txt
# (FMI 3.0 section 2.5.1.1 "Directory licenses": license.spdx, license.txt or license.html; the
# standard "strongly recommends" bundling every license of the FMU's contents; FMI 2.0 has no
# such folder, so both versions use FMI 3.0's layout), footfall's own LICENSE (-DPROJECT_LICENSE),
# and for each bundled library and each package compiled into the binary (-DCOMPILED_IN: a
# "|"-separated list of files owned by those packages, e.g. a static archive or a header) the Debian
# package's copyright file (/usr/share/doc/<package>/copyright, which carries the license
# texts) plus the /usr/share/common-licenses texts it refers to. A file no Debian package owns
# (a build outside Debian) is listed as such, with a warning.
# Usage: cmake -DBINARY=<absolute path of binaries/<platform>/<id>.so> [-DDOC=<dir>
#        -DPROJECT_LICENSE=<file> -DCOMPILED_IN=<a|b>] -P bundle_libs.cmake
cmake_minimum_required(VERSION 3.17)  # IN_LIST, ZIP_LISTS
if(NOT BINARY)
  message(FATAL_ERROR "bundle_libs.cmake: BINARY not set")
endif()
get_filename_component(dir "${BINARY}" DIRECTORY)
get_filename_component(binary_name "${BINARY}" NAME)
# The folder is emptied below: only an FMU's platform folder (FMI 2.0 linux64, FMI 3.0
# x86_64-linux) given by an absolute path that is no glob pattern, holding the binary.
if(NOT IS_ABSOLUTE "${BINARY}" OR NOT EXISTS "${BINARY}" OR IS_DIRECTORY "${BINARY}"
   OR NOT dir MATCHES "/binaries/(linux64|x86_64-linux)$" OR dir MATCHES "[][*?]")
  message(FATAL_ERROR "bundle_libs.cmake: BINARY must be an existing binary in an FMU's "
                      "binaries/linux64 or binaries/x86_64-linux folder, given by an absolute "
                      "path without [ ] * ?: ${BINARY}")
endif()
# Start from the binary alone: the files (not folders) other than the binary, copies bundled
# by an earlier build (which ldd would find through $ORIGIN, hiding their system origin, or
# which the binary may no longer need), are removed.
file(GLOB earlier LIST_DIRECTORIES false "${dir}/*")
foreach(f IN LISTS earlier)
  get_filename_component(n "${f}" NAME)
  get_filename_component(d "${f}" DIRECTORY)
  if(d STREQUAL dir AND NOT n STREQUAL binary_name)
    file(REMOVE "${f}")
  endif()
endforeach()
execute_process(COMMAND env -u LD_LIBRARY_PATH ldd "${BINARY}"
                OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ldd ${BINARY} failed")
endif()
string(REPLACE "\n" ";" lines "${out}")
set(base_regex "^(linux-vdso|ld-linux|libc\\.so|libm\\.so|libstdc\\+\\+\\.so|libgcc_s\\.so|libpthread\\.so|libdl\\.so|librt\\.so)")
set(bundled_names "")
set(bundled_paths "")
foreach(line IN LISTS lines)
  string(STRIP "${line}" line)
  if(line MATCHES "not found")
    message(FATAL_ERROR "bundle_libs.cmake: ${BINARY} needs a library that is not found: ${line}")
  endif()
  if(line MATCHES "^([^ ]+) => ([^ ]+) \\(")
    set(name "${CMAKE_MATCH_1}")
    set(path "${CMAKE_MATCH_2}")
    if(name MATCHES "${base_regex}")
      continue()
    endif()
    get_filename_component(pdir "${path}" DIRECTORY)
    if(pdir STREQUAL dir)
      continue()
    endif()
    get_filename_component(real "${path}" REALPATH)
    file(COPY_FILE "${real}" "${dir}/${name}")
    message(STATUS "bundled ${name} (${real})")
    list(APPEND bundled_names "${name}")
    list(APPEND bundled_paths "${path}")
  endif()
endforeach()

if(NOT DOC)
  return()
endif()
set(lic "${DOC}/licenses")
file(MAKE_DIRECTORY "${lic}")
set(copied_common "")

# The Debian package owning `file` ("" when none), its copyright file copied to lic/<package>.txt
# with the common-licenses texts it names.
# dpkg knows a file by the path its package ships (on merged-/usr systems /lib/... may be what
# it knows for what is /usr/lib/...): the path as given, its real path, and that without /usr.
function(package_license file out_package)
  get_filename_component(real "${file}" REALPATH)
  string(REGEX REPLACE "^/usr/" "/" unmerged "${real}")
  set(pkg "")
  foreach(candidate IN ITEMS "${file}" "${real}" "${unmerged}")
    execute_process(COMMAND dpkg-query -S "${candidate}" OUTPUT_VARIABLE owner RESULT_VARIABLE rc
                    ERROR_QUIET)
    if(rc EQUAL 0 AND owner MATCHES "^([^:, ]+)")
      set(pkg "${CMAKE_MATCH_1}")
      break()
    endif()
  endforeach()
  set(copyright "/usr/share/doc/${pkg}/copyright")
  if(pkg STREQUAL "" OR NOT EXISTS "${copyright}")
    message(WARNING "bundle_libs.cmake: no Debian copyright file for ${file}; its license is not in the FMU")
    set(${out_package} "" PARENT_SCOPE)
    return()
  endif()
  file(READ "${copyright}" text)
  file(WRITE "${lic}/${pkg}.txt" "${text}")
  string(REGEX MATCHALL "/usr/share/common-licenses/[A-Za-z0-9.+-]*[A-Za-z0-9+-]" refs "${text}")
  foreach(ref IN LISTS refs)
    get_filename_component(n "${ref}" NAME)
    if(EXISTS "${ref}" AND NOT IS_DIRECTORY "${ref}" AND NOT n IN_LIST copied_common)
      file(READ "${ref}" common)
      file(WRITE "${lic}/common-licenses-${n}.txt" "${common}")
      list(APPEND copied_common "${n}")
    endif()
  endforeach()
  set(copied_common "${copied_common}" PARENT_SCOPE)
  set(${out_package} "${pkg}" PARENT_SCOPE)
endfunction()

string(REPLACE "|" ";" COMPILED_IN "${COMPILED_IN}")
set(index "Licenses of this FMU's contents. This file is the entry point FMI 3.0 names\n")
string(APPEND index "(section 2.5.1.1, documentation/licenses/license.txt).\n\n")
string(APPEND index "footfall (the FMU's own code in ${binary_name}, resources/ and documentation/):\n")
if(PROJECT_LICENSE)
  file(READ "${PROJECT_LICENSE}" text)
  file(WRITE "${lic}/footfall.txt" "${text}")
  string(APPEND index "  footfall.txt\n")
endif()
# One line of the index for `file` (prefix: "" or "<library>, "): its package's license file,
# or that no package owns it.
macro(index_line file prefix)
  package_license("${file}" pkg)
  if(pkg STREQUAL "")
    string(APPEND index "  ${prefix}no Debian package owns ${file} on the build machine; see its project\n")
  else()
    string(APPEND index "  ${prefix}${pkg}: ${pkg}.txt\n")
  endif()
endmacro()
string(APPEND index "\nCompiled into ${binary_name} (Debian package: its copyright file):\n")
foreach(f IN LISTS COMPILED_IN)
  index_line("${f}" "")
endforeach()
string(APPEND index "\nShared libraries in the binaries folder (library, Debian package: its copyright file):\n")
foreach(name real IN ZIP_LISTS bundled_names bundled_paths)
  index_line("${real}" "${name}, ")
endforeach()
if(copied_common)
  string(APPEND index "\nLicense texts those copyright files refer to (/usr/share/common-licenses):\n")
  foreach(n IN LISTS copied_common)
    string(APPEND index "  ${n}: common-licenses-${n}.txt\n")
  endforeach()
endif()
file(WRITE "${lic}/license.txt" "${index}")
