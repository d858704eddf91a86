# SPDX-License-Identifier: BSD-3-Clause
# CPack pre-build script for the .debs (CPACK_PRE_BUILD_SCRIPTS): each component is staged as
# `cmake --install --component <c>` writes it, under <stage>/<c>/usr. Debian puts things
# elsewhere (as its VTK and ParaView packages do):
#   lib/lib*.so*, lib/*.a, lib/cmake, lib/vtk  -> lib/<multiarch>/...
#   <python dir>/phongshading                  -> lib/python3/dist-packages/phongshading
#   lib/paraview-plugins/PhongShading          -> lib/<multiarch>/paraview-5.11/plugins/PhongShading
# The libraries are then on the dynamic linker's default path: the run paths go. The CMake
# package's files locate the prefix from their own folder, one level deeper now: they are
# adjusted (and checked). Each package gets its copyright and changelog; the library package
# its shlibs file and its Depends (dpkg-shlibdeps, run here: see PhongShadingCPack.cmake);
# phongshade its man page.
set(stage "${CPACK_TEMPORARY_DIRECTORY}")
set(prefix "${CPACK_PACKAGING_INSTALL_PREFIX}")
set(libdir "${CPACK_PHONGSHADING_LIBDIR}")
set(ma "${CPACK_PHONGSHADING_MULTIARCH}")
set(malib "lib/${ma}")

function (deb_fail)
  message(FATAL_ERROR "PhongShadingDebLayout: ${ARGN}")
endfunction ()

# Moves <usr>/<from> to <usr>/<to> (a file or a folder), then removes the folders left empty.
function (deb_move usr from to)
  if (NOT EXISTS "${usr}/${from}" AND NOT IS_SYMLINK "${usr}/${from}")
    return ()
  endif ()
  get_filename_component(parent "${usr}/${to}" DIRECTORY)
  file(MAKE_DIRECTORY "${parent}")
  file(RENAME "${usr}/${from}" "${usr}/${to}")
  get_filename_component(dir "${usr}/${from}" DIRECTORY)
  while (NOT dir STREQUAL "${usr}" AND IS_DIRECTORY "${dir}")
    file(GLOB left "${dir}/*")
    if (left)
      break ()
    endif ()
    file(REMOVE_RECURSE "${dir}")
    get_filename_component(dir "${dir}" DIRECTORY)
  endwhile ()
endfunction ()

# Moves the libraries (real files and links) matching <glob> from lib/ to lib/<multiarch>/.
function (deb_move_libs usr glob)
  file(GLOB libs LIST_DIRECTORIES false RELATIVE "${usr}/${libdir}" "${usr}/${libdir}/${glob}")
  foreach (l IN LISTS libs)
    deb_move("${usr}" "${libdir}/${l}" "${malib}/${l}")
  endforeach ()
endfunction ()

# What dh_strip removes beyond CMake's install-time strip: the .comment and .note sections
# (lintian: binary-has-unneeded-section, static-library-has-unneeded-sections).
find_program(deb_strip NAMES strip)
function (deb_strip_sections)
  foreach (f IN LISTS ARGN)
    if (IS_SYMLINK "${f}")
      continue ()
    endif ()
    if (f MATCHES "\\.a$")
      set(args --strip-debug --enable-deterministic-archives)
    else ()
      set(args --strip-unneeded)
    endif ()
    execute_process(COMMAND "${deb_strip}" ${args} --remove-section=.comment
      --remove-section=.note "${f}" RESULT_VARIABLE rc)
    if (rc)
      deb_fail("strip ${f} failed")
    endif ()
  endforeach ()
endfunction ()

function (deb_remove_rpath)
  foreach (f IN LISTS ARGN)
    if (NOT IS_SYMLINK "${f}")
      file(RPATH_REMOVE FILE "${f}")
      deb_strip_sections("${f}")
    endif ()
  endforeach ()
endfunction ()

# string(REPLACE) that must find what it replaces (a CMake upgrade changing the generated
# files fails the packaging rather than shipping a package that points at the wrong folder).
function (deb_patch file from to)
  file(READ "${file}" text)
  string(FIND "${text}" "${from}" at)
  if (at EQUAL -1)
    deb_fail("${file}: no '${from}' to adjust for lib/${ma}")
  endif ()
  string(REPLACE "${from}" "${to}" text "${text}")
  file(WRITE "${file}" "${text}")
endfunction ()

# Debian documentation: copyright (DEP-5) and changelog.gz (a native package: no Debian
# revision), both 0644 under usr/share/doc/<package>.
string(TIMESTAMP now "%a, %d %b %Y %H:%M:%S +0000" UTC) # SOURCE_DATE_EPOCH when set
function (deb_docs usr package)
  set(doc "${usr}/share/doc/${package}")
  file(MAKE_DIRECTORY "${doc}")
  configure_file("${CPACK_PHONGSHADING_SOURCE_DIR}/cmake/deb/copyright" "${doc}/copyright" COPYONLY)
  file(WRITE "${doc}/changelog"
    "${CPACK_DEBIAN_PACKAGE_SOURCE} (${CPACK_PHONGSHADING_VERSION}) unstable; urgency=medium\n\n"
    "  * Built with cpack from the PhongShading sources.\n\n"
    " -- ${CPACK_DEBIAN_PACKAGE_MAINTAINER}  ${now}\n")
  execute_process(COMMAND gzip -9nf "${doc}/changelog" RESULT_VARIABLE rc)
  if (rc)
    deb_fail("gzip ${doc}/changelog failed")
  endif ()
endfunction ()

# Each component's CPACK_DEBIAN_<C>_DESCRIPTION starts with its own synopsis line: without the
# package-wide summary CPack does not put that in front of it (variables set here reach CPack's
# DEB generator, which runs after this script).
unset(CPACK_PACKAGE_DESCRIPTION_SUMMARY)

foreach (component IN LISTS CPACK_COMPONENTS_ALL)
  string(TOUPPER "${component}" c)
  set(package "${CPACK_DEBIAN_${c}_PACKAGE_NAME}")
  set(usr "${stage}/${component}${prefix}")
  if (NOT IS_DIRECTORY "${usr}")
    deb_fail("no ${usr} in the staging tree (component ${component})")
  endif ()

  if (component STREQUAL "runtime")
    deb_move_libs("${usr}" "lib*.so.*")
    file(GLOB libs LIST_DIRECTORIES false "${usr}/${malib}/lib*.so.*")
    deb_remove_rpath(${libs})
    # shlibs: one line per SONAME, libfoo.so.0.1 -> "libfoo 0.1 <package> (>= <version>)".
    set(shlibs "")
    set(real)
    foreach (l IN LISTS libs)
      if (IS_SYMLINK "${l}")
        continue ()
      endif ()
      list(APPEND real "${l}")
      execute_process(COMMAND "${CPACK_READELF_EXECUTABLE}" -d "${l}" OUTPUT_VARIABLE dyn
        RESULT_VARIABLE rc)
      if (rc OR NOT dyn MATCHES "\\(SONAME\\)[^\n]*\\[([^]\n]+)\\.so\\.([^]\n]+)\\]")
        deb_fail("${l}: no SONAME")
      endif ()
      string(APPEND shlibs
        "${CMAKE_MATCH_1} ${CMAKE_MATCH_2} ${package} (>= ${CPACK_PHONGSHADING_VERSION})\n")
    endforeach ()
    if (NOT real)
      deb_fail("no shared libraries staged in ${usr}/${malib}")
    endif ()
    file(WRITE "${CPACK_PHONGSHADING_DEB_SHLIBS}" "${shlibs}")
    # Depends: dpkg-shlibdeps on the libraries (what CPack would run, without its ldconfig
    # scripts); the libraries' own inter-dependencies resolve in the staged folder.
    set(work "${stage}/${component}-shlibdeps")
    file(MAKE_DIRECTORY "${work}/debian")
    file(WRITE "${work}/debian/control" "")
    execute_process(COMMAND dpkg-shlibdeps -O --ignore-missing-info "-l${usr}/${malib}" ${real}
      WORKING_DIRECTORY "${work}" OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc
      OUTPUT_STRIP_TRAILING_WHITESPACE)
    file(REMOVE_RECURSE "${work}")
    if (rc OR NOT out MATCHES "shlibs:Depends=([^\n]+)")
      deb_fail("dpkg-shlibdeps on ${real}: ${err}")
    endif ()
    set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS "${CMAKE_MATCH_1}")
    # The libraries share one package named after their common stem and SONAME version
    # (Policy 8.1, as Debian's libvtk9.1): lintian's heuristic wants one SONAME equal to it.
    file(MAKE_DIRECTORY "${usr}/share/lintian/overrides")
    file(WRITE "${usr}/share/lintian/overrides/${package}"
      "# The PhongShading libraries change SONAME together (libphongshading*.so.0.1): one\n"
      "# package named after their common stem and version, as Debian's libvtk9.1 is.\n"
      "${package}: package-name-doesnt-match-sonames\n")
  elseif (component STREQUAL "development")
    deb_move_libs("${usr}" "lib*.so")
    # The static client-server wrappers only the plugin links: no exported target uses them.
    file(GLOB wrappers "${usr}/${libdir}/lib*CS.a")
    if (wrappers)
      file(REMOVE ${wrappers})
    endif ()
    deb_move_libs("${usr}" "lib*.a")
    file(GLOB archives "${usr}/${malib}/lib*.a")
    deb_strip_sections(${archives})
    deb_move("${usr}" "${libdir}/vtk" "${malib}/vtk")
    deb_move("${usr}" "${libdir}/cmake" "${malib}/cmake")
    set(cmake "${usr}/${malib}/cmake/PhongShading")
    if (NOT EXISTS "${cmake}/PhongShadingConfig.cmake")
      deb_fail("no PhongShadingConfig.cmake staged")
    endif ()
    # lib/cmake/PhongShading -> lib/<ma>/cmake/PhongShading: one more folder up to the prefix,
    # and the libraries and hierarchy files under lib/<ma>.
    deb_patch("${cmake}/PhongShadingConfig.cmake" "/../../../\" ABSOLUTE)"
      "/../../../../\" ABSOLUTE)")
    set(up "get_filename_component(_IMPORT_PREFIX \"\${_IMPORT_PREFIX}\" PATH)\n")
    set(first "get_filename_component(_IMPORT_PREFIX \"\${CMAKE_CURRENT_LIST_FILE}\" PATH)\n")
    deb_patch("${cmake}/PhongShading-targets.cmake" "${first}" "${first}${up}")
    file(GLOB configs "${cmake}/PhongShading-targets-*.cmake")
    foreach (f IN LISTS configs)
      deb_patch("${f}" "\${_IMPORT_PREFIX}/${libdir}/" "\${_IMPORT_PREFIX}/${malib}/")
    endforeach ()
    set(props "${cmake}/PhongShading-vtk-module-properties.cmake")
    set(first "set(_vtk_module_import_prefix \"\${CMAKE_CURRENT_LIST_DIR}\")\n")
    set(up "get_filename_component(_vtk_module_import_prefix \"\${_vtk_module_import_prefix}\" DIRECTORY)\n")
    deb_patch("${props}" "${first}" "${first}${up}")
    deb_patch("${props}" "/${libdir}/vtk/hierarchy/" "/${malib}/vtk/hierarchy/")
    file(GLOB_RECURSE left LIST_DIRECTORIES false RELATIVE "${usr}/${libdir}" "${usr}/${libdir}/*")
    list(FILTER left EXCLUDE REGEX "^${ma}/")
    if (left)
      deb_fail("left in ${libdir}/ of ${package}: ${left}")
    endif ()
  elseif (component STREQUAL "python")
    deb_move("${usr}" "${CPACK_PHONGSHADING_PYTHON_DIR}/phongshading"
      "${CPACK_PHONGSHADING_DEB_PYTHON_DIR}/phongshading")
    file(GLOB modules "${usr}/${CPACK_PHONGSHADING_DEB_PYTHON_DIR}/phongshading/*.so")
    if (NOT modules)
      deb_fail("no Python extension modules staged")
    endif ()
    deb_remove_rpath(${modules})
  elseif (component STREQUAL "plugin")
    deb_move("${usr}" "${CPACK_PHONGSHADING_PLUGIN_DIR}" "${CPACK_PHONGSHADING_DEB_PLUGIN_DIR}")
    set(plugin "${usr}/${CPACK_PHONGSHADING_DEB_PLUGIN_DIR}/PhongShading.so")
    if (NOT EXISTS "${plugin}")
      deb_fail("no plugin staged at ${plugin}")
    endif ()
    deb_remove_rpath("${plugin}")
  elseif (component STREQUAL "phongshade")
    deb_remove_rpath("${usr}/bin/phongshade")
    set(man "${usr}/share/man/man1")
    file(MAKE_DIRECTORY "${man}")
    configure_file("${CPACK_PHONGSHADING_SOURCE_DIR}/cmake/deb/phongshade.1" "${man}/phongshade.1" COPYONLY)
    execute_process(COMMAND gzip -9nf "${man}/phongshade.1" RESULT_VARIABLE rc)
    if (rc)
      deb_fail("gzip phongshade.1 failed")
    endif ()
  endif ()

  deb_docs("${usr}" "${package}")
  # Debian wants 0644 files and 0755 folders whatever the umask of the build.
  if (IS_DIRECTORY "${usr}/share")
    execute_process(COMMAND chmod -R u=rwX,go=rX "${usr}/share")
  endif ()
endforeach ()
