# The producer test: Blender (Debian's `blender`, background mode) builds a skinned and a
# shape-key animation and exports them as FBX, glTF and Collada with its own evaluated frames
# (make_animations.py); test_blender_import.cpp reads every file with SparseDG and compares.
# The Blender run is a CTest fixture that the comparisons require; RESOURCE_LOCK blender keeps
# Blender runs (this one and other Blender tests) from running at the same time.
find_program(BLENDER_PROGRAM blender)
if(NOT BLENDER_PROGRAM)
  message(WARNING "blender not found: the Blender import tests are not registered (./setup.sh installs it)")
  return()
endif()

set(BLENDER_ANIMATIONS ${CMAKE_CURRENT_BINARY_DIR}/animations)
add_test(NAME "blender: make the animations (FBX, glTF, Collada and Blender's frames)"
         COMMAND ${BLENDER_PROGRAM} -b --factory-startup --python-exit-code 1
                 --python ${CMAKE_CURRENT_SOURCE_DIR}/make_animations.py -- ${BLENDER_ANIMATIONS})
set_tests_properties("blender: make the animations (FBX, glTF, Collada and Blender's frames)" PROPERTIES
                     FIXTURES_SETUP blender_animations RESOURCE_LOCK blender TIMEOUT 300)

add_executable(test_blender_import test_blender_import.cpp)
target_link_libraries(test_blender_import PRIVATE sparsedg_test_support sparsedg_warnings)
target_compile_definitions(test_blender_import PRIVATE SPARSEDG_BLENDER_ANIMATIONS="${BLENDER_ANIMATIONS}")
catch_discover_tests(test_blender_import TEST_PREFIX "test_blender_import: " EXTRA_ARGS --warn NoTests
                     PROPERTIES FIXTURES_REQUIRED blender_animations RESOURCE_LOCK blender TIMEOUT 600)

# The add-on (app/blender), installed from the zip the build makes into scratch user folders,
# on the skinned FBX of the fixture (test_blender_addon.py says what it checks).
if(TARGET sparsedg_blender_addon)
  set(addon_test "blender: the add-on decomposes, poses live with the DG reconstruction and animates a keyed slider")
  set(addon_scratch ${CMAKE_CURRENT_BINARY_DIR}/addon)
  add_test(NAME "${addon_test}"
           COMMAND ${BLENDER_PROGRAM} -b --factory-startup --python-exit-code 1
                   --python ${CMAKE_CURRENT_SOURCE_DIR}/test_blender_addon.py --
                   ${SPARSEDG_BLENDER_ADDON_ZIP} ${BLENDER_ANIMATIONS}/skin.fbx $<TARGET_FILE:sparsedg_cli> ${addon_scratch}/output)
  set_tests_properties("${addon_test}" PROPERTIES
    ENVIRONMENT "BLENDER_USER_SCRIPTS=${addon_scratch}/scripts;BLENDER_USER_CONFIG=${addon_scratch}/config"
    FIXTURES_REQUIRED blender_animations RESOURCE_LOCK blender TIMEOUT 300)
  # The posing rig of empties (test_blender_markers.py says what it checks).
  set(markers_test "blender: marker empties pose the mesh live with mesh IK and bake as keys")
  set(markers_scratch ${CMAKE_CURRENT_BINARY_DIR}/markers)
  add_test(NAME "${markers_test}"
           COMMAND ${BLENDER_PROGRAM} -b --factory-startup --python-exit-code 1
                   --python ${CMAKE_CURRENT_SOURCE_DIR}/test_blender_markers.py --
                   ${SPARSEDG_BLENDER_ADDON_ZIP} ${BLENDER_ANIMATIONS}/skin.fbx ${markers_scratch}/output)
  set_tests_properties("${markers_test}" PROPERTIES
    ENVIRONMENT "BLENDER_USER_SCRIPTS=${markers_scratch}/scripts;BLENDER_USER_CONFIG=${markers_scratch}/config"
    FIXTURES_REQUIRED blender_animations RESOURCE_LOCK blender TIMEOUT 300)
endif()

# The surface round trip: our glTF of the textured tube imported into Blender again has the
# source's UV map and materials (and passes the validator, tests/gltf/validator).
add_executable(test_blender_surface test_blender_surface.cpp)
target_link_libraries(test_blender_surface PRIVATE sparsedg_gltf_test_support sparsedg_warnings)
target_compile_definitions(test_blender_surface PRIVATE SPARSEDG_BLENDER_ANIMATIONS="${BLENDER_ANIMATIONS}"
                                                        SPARSEDG_GLTF_TEST_DIR="${PROJECT_SOURCE_DIR}/tests/gltf")
catch_discover_tests(test_blender_surface TEST_PREFIX "test_blender_surface: " EXTRA_ARGS --warn NoTests
                     PROPERTIES FIXTURES_REQUIRED blender_animations RESOURCE_LOCK blender TIMEOUT 600)

# data/cloth-figure made again: scripts/make_cloth_figure.py runs for 3 frames (27 simulated,
# about 15 s) and its frame 0 must be the stored set's (check_cloth_figure.py: same triangles,
# same vertices within the noise, and exactly after the set's noise). Labelled blender.
set(cloth_test "blender: scripts/make_cloth_figure.py makes data/cloth-figure's frame 0 and triangles again")
add_test(NAME "${cloth_test}"
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_cloth_figure.py ${BLENDER_PROGRAM}
                 $<TARGET_FILE:sparsedg_cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cloth-figure)
set_tests_properties("${cloth_test}" PROPERTIES RESOURCE_LOCK blender TIMEOUT 300 LABELS blender)

# An OBJ exported from a textured input (sparsedg convert) opens in Blender with its object name
# and its image, copied beside it (check_obj_texture.py; a few seconds).
set(obj_texture_test "blender: an exported textured OBJ opens with its object and image")
add_test(NAME "${obj_texture_test}"
         COMMAND ${BLENDER_PROGRAM} -b --factory-startup --python-exit-code 1
                 --python ${CMAKE_CURRENT_SOURCE_DIR}/check_obj_texture.py --
                 $<TARGET_FILE:sparsedg_cli> ${CMAKE_CURRENT_BINARY_DIR}/obj-texture)
set_tests_properties("${obj_texture_test}" PROPERTIES RESOURCE_LOCK blender TIMEOUT 300 LABELS blender)
