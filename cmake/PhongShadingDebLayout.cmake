# CPack pre-build script for the .deb (CPACK_PRE_BUILD_SCRIPTS): the staged tree is what
# `cmake --install` writes, under usr/. Debian's python3 and ParaView look elsewhere:
#   usr/<python dir>/phongshading      -> usr/lib/python3/dist-packages/phongshading
#   usr/lib/paraview-plugins/PhongShading -> usr/lib/<multiarch>/paraview-5.11/plugins/PhongShading
# Both keep their libraries reachable: the Python modules' run path $ORIGIN/../../.. is /usr/lib
# from either folder; the plugin keeps the second of its two run paths. Adds the Debian
# documentation (copyright, changelog) and the man page.
set(stage "${CPACK_TEMPORARY_DIRECTORY}")
set(usr "${stage}${CPACK_PACKAGING_INSTALL_PREFIX}")
if (NOT IS_DIRECTORY "${usr}/lib")
  message(FATAL_ERROR "PhongShadingDebLayout: no ${usr}/lib in the staging tree")
endif ()

function (phongshading_move from to)
  if (NOT IS_DIRECTORY "${usr}/${from}")
    return ()
  endif ()
  get_filename_component(parent "${usr}/${to}" DIRECTORY)
  file(MAKE_DIRECTORY "${parent}")
  file(RENAME "${usr}/${from}" "${usr}/${to}")
  # Remove the folders left empty (e.g. usr/lib/python3.11/site-packages).
  get_filename_component(dir "${usr}/${from}" DIRECTORY)
  while (NOT dir STREQUAL "${usr}/lib" AND IS_DIRECTORY "${dir}")
    file(GLOB left "${dir}/*")
    if (left)
      break ()
    endif ()
    file(REMOVE_RECURSE "${dir}")
    get_filename_component(dir "${dir}" DIRECTORY)
  endwhile ()
endfunction ()

phongshading_move("${CPACK_PHONGSHADING_PYTHON_DIR}/phongshading"
  "${CPACK_PHONGSHADING_DEB_PYTHON_DIR}/phongshading")
phongshading_move("${CPACK_PHONGSHADING_PLUGIN_DIR}" "${CPACK_PHONGSHADING_DEB_PLUGIN_DIR}")
set(plugin "${usr}/${CPACK_PHONGSHADING_DEB_PLUGIN_DIR}/PhongShading.so")
if (EXISTS "${plugin}")
  file(RPATH_CHANGE FILE "${plugin}" OLD_RPATH "$ORIGIN/../..:$ORIGIN/../../../.."
    NEW_RPATH "$ORIGIN/../../../..")
endif ()

# The static client-server wrappers only the plugin links: no exported target uses them.
file(GLOB wrappers "${usr}/lib/lib*CS.a")
if (wrappers)
  file(REMOVE ${wrappers})
endif ()

# Debian documentation: copyright, changelog (gzip -9n), and phongshade(1).
set(doc "${usr}/share/doc/${CPACK_PACKAGE_NAME}")
file(MAKE_DIRECTORY "${doc}" "${usr}/share/man/man1")
configure_file("${CPACK_PHONGSHADING_SOURCE_DIR}/cmake/deb/copyright" "${doc}/copyright" COPYONLY)
string(TIMESTAMP now "%a, %d %b %Y %H:%M:%S +0000" UTC)
file(WRITE "${doc}/changelog"
  "${CPACK_PACKAGE_NAME} (${CPACK_PHONGSHADING_VERSION}) unstable; urgency=medium\n\n"
  "  * Built with cpack from the PhongShading sources.\n\n"
  " -- ${CPACK_DEBIAN_PACKAGE_MAINTAINER}  ${now}\n")
configure_file("${CPACK_PHONGSHADING_SOURCE_DIR}/cmake/deb/phongshade.1"
  "${usr}/share/man/man1/phongshade.1" COPYONLY)
foreach (f IN ITEMS "${doc}/changelog" "${usr}/share/man/man1/phongshade.1")
  execute_process(COMMAND gzip -9nf "${f}" RESULT_VARIABLE rc)
  if (rc)
    message(FATAL_ERROR "PhongShadingDebLayout: gzip ${f} failed")
  endif ()
endforeach ()
# Debian wants 0644 files and 0755 folders whatever the umask of the build.
execute_process(COMMAND chmod -R u=rwX,go=rX "${usr}/share")
