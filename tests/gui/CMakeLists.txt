# GUI tests (Qt6 + VTK): Qt Test drives the real application (sparsedg_studio_lib, the code the
# executable runs). Each test function is its own CTest test named "gui: <function>". They run on
# the current X display when DISPLAY is set (e.g. ctest inside xvfb-run) and under their own
# `xvfb-run -a -s "-screen 0 1280x1024x24"` otherwise (run_with_display.sh); QT_QPA_PLATFORM=xcb
# because the offscreen platform has no OpenGL for VTK.
find_package(Qt6 6.2 REQUIRED COMPONENTS Test)

add_executable(test_studio_gui test_studio_gui.cpp)
set_target_properties(test_studio_gui PROPERTIES AUTOMOC ON)
target_link_libraries(test_studio_gui PRIVATE sparsedg_studio_lib Qt6::Test sparsedg_warnings)
target_compile_definitions(test_studio_gui PRIVATE
  SPARSEDG_EXAMPLE_DIR="${PROJECT_SOURCE_DIR}/resources/example"
  SPARSEDG_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  SPARSEDG_CLI="$<TARGET_FILE:sparsedg_cli>"
  SPARSEDG_STUDIO="$<TARGET_FILE:sparsedg_studio>")
add_dependencies(test_studio_gui sparsedg_cli sparsedg_studio)

set(GUI_TESTS
  openSequenceAndDecompose
  selectComponentSetWeightsExportPose
  viewShowsMeshAndChangesWithWeight
  componentListShowsLocality
  logColoursShowSmallMagnitudes
  cancelKeepsPreviousResult
  wheelOverUnfocusedSpinBoxScrollsDock
  lambdaChosenByValidationIsReportedAndUpToDate
  ctrlReturnStartsDecomposition
  exportDialogStartsNextToInput
  parameterChangeMarksOutOfDate
  errorsNameTheFile
  errorDialogIsNotModal
  saveAndOpenResult
  exportAnimation
  exportAnimationMatchesCli
  exportGltfMatchesCli
  exportsKeepTheInputSurface
  openReferenceToolAnimation
  openSceneAsksWhichMesh
  timelineClickMovesFrame
  playbackAdvancesFrames
  dragAndDropFolder
  addSequenceFolder
  settingsAndRecentFilesPersist
  compareRunsBothMethods
  evaluationPlotsBothMethods
  sequenceFolderDialogListsFrames
  dragHandleFollowsCursorAndUndoes
  pinnedHandleHoldsWhileAnotherIsDragged
  shiftClickPinHoldsWhileAnotherIsDragged
  localDragStaysWithinFalloffVertex
  localDragStaysWithinFalloffDeformationGradient
  dragFalloffPersistsAndZeroIsWeightsOnly
  clearLocalEditsIsUndoable
  showWhatMovedColoursTheEditedPose
  materialGroupsColourTheView
  sliderDragIsOneUndoStep
  poseLibrarySavedWithResult
  sessionRestoredAfterKill
  sessionKeepsHandlesAndUnsavedPoses
  poseLibraryKeepsLocalEdits
  sessionKeepsLocalEdits
  sliderUpdateRateExample
  sliderUpdateRateIctFacehead
)
foreach(fn ${GUI_TESTS})
  add_test(NAME "gui: ${fn}"
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_with_display.sh $<TARGET_FILE:test_studio_gui> ${fn})
  # One display at a time: under `xvfb-run ctest -j` they all share one X server, where parallel
  # windows would take each other's focus and input.
  set_tests_properties("gui: ${fn}" PROPERTIES TIMEOUT 900 LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=xcb"
                       RESOURCE_LOCK display)
endforeach()
