# The Blender add-on as the zip Blender's "Install add-on" takes: io_reactgan.zip holding
# the io_reactgan/ folder, rebuilt whenever one of its files changes.
file(GLOB addon_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io_reactgan/*.py)
set(addon_zip ${CMAKE_BINARY_DIR}/io_reactgan.zip)
# The .py files by name, so that a __pycache__ left in the source tree never ships.
set(addon_members)
foreach(file ${addon_files})
  file(RELATIVE_PATH member ${CMAKE_CURRENT_SOURCE_DIR} ${file})
  list(APPEND addon_members ${member})
endforeach()
add_custom_command(
  OUTPUT ${addon_zip}
  COMMAND ${CMAKE_COMMAND} -E tar cf ${addon_zip} --format=zip -- ${addon_members}
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  DEPENDS ${addon_files}
  COMMENT "Packaging the Blender add-on: io_reactgan.zip")
add_custom_target(blender_addon ALL DEPENDS ${addon_zip})
set(REACTGAN_BLENDER_ADDON_ZIP ${addon_zip} PARENT_SCOPE)
