# GUI tests (Qt6 + VTK): Qt Test drives the real application (sparsedg_studio_lib, the code the
# executable runs). One test executable per folder of app/studio (test_window for window/, ...),
# sharing the fixture and helpers of gui_test_support. Each test function is its own CTest test
# named "gui: <function>". They run on the current X display when DISPLAY is set (e.g. ctest inside
# xvfb-run) and under their own `xvfb-run -a -s "-screen 0 1280x1024x24"` otherwise
# (run_with_display.sh); QT_QPA_PLATFORM=xcb because the offscreen platform has no OpenGL for VTK.
find_package(Qt6 6.2 REQUIRED COMPONENTS Test)

add_library(studio_gui_test_support STATIC gui_test_support.cpp gui_test_support.h drag_test_support.cpp drag_test_support.h)
set_target_properties(studio_gui_test_support PROPERTIES AUTOMOC ON)
target_link_libraries(studio_gui_test_support PUBLIC sparsedg_studio_lib Qt6::Test PRIVATE sparsedg_warnings)
target_include_directories(studio_gui_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(studio_gui_test_support PRIVATE
  SPARSEDG_EXAMPLE_DIR="${PROJECT_SOURCE_DIR}/resources/example"
  SPARSEDG_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  SPARSEDG_DOCS_DIR_FOR_TESTS="${PROJECT_SOURCE_DIR}/docs"
  SPARSEDG_PROJECT_VERSION="${PROJECT_VERSION}"
  SPARSEDG_CLI="$<TARGET_FILE:sparsedg_cli>"
  SPARSEDG_STUDIO="$<TARGET_FILE:sparsedg_studio>")
add_dependencies(studio_gui_test_support sparsedg_cli sparsedg_studio)

# studio_gui_tests(<executable> <function>...): <executable>.cpp and a CTest test per function.
# A test function not listed (e.g. test_editing's dragUpdateTimeOnResult, which needs a result
# file of the user's) is run by hand: `<executable> <function>`.
function(studio_gui_tests executable)
  add_executable(${executable} ${executable}.cpp)
  set_target_properties(${executable} PROPERTIES AUTOMOC ON)
  target_link_libraries(${executable} PRIVATE studio_gui_test_support sparsedg_warnings)
  foreach(fn ${ARGN})
    add_test(NAME "gui: ${fn}"
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_with_display.sh $<TARGET_FILE:${executable}> ${fn})
    # One display at a time: under `xvfb-run ctest -j` they all share one X server, where parallel
    # windows would take each other's focus and input.
    set_tests_properties("gui: ${fn}" PROPERTIES TIMEOUT 900 LABELS gui ENVIRONMENT "QT_QPA_PLATFORM=xcb"
                         RESOURCE_LOCK display)
  endforeach()
endfunction()

studio_gui_tests(test_window
  openSequenceAndDecompose
  openWithUnsavedPosesAsksAndCancelKeepsThem
  openWithLocalEditsAsksAndSaveKeepsThem
  quitWithUnsavedWorkAsks
  undoFromSpinBoxUndoesTheLastWeightChange
  firstStartFitsSmallScreens
  ctrlReturnStartsDecomposition
  errorDialogIsNotModal
  dragAndDropFolder
  settingsAndRecentFilesPersist
  exportDialogStartsNextToInput
  compareRunsBothMethods
  evaluationPlotsBothMethods
  sequenceFolderDialogListsFrames
  tooltipsAreWrapped
  helpShortcutsListEveryAction
  shortcutTableInDocsIsCurrent
  helpDocumentationAndAbout)

studio_gui_tests(test_docks
  selectComponentSetWeightsExportPose
  componentListShowsLocality
  lambdaChosenByValidationIsReportedAndUpToDate
  wheelOverUnfocusedSpinBoxScrollsDock
  timelineClickMovesFrame
  timelineAxesTickAtRoundValues
  poseLibrarySavedWithResult
  poseLibraryKeepsLocalEdits)

studio_gui_tests(test_document
  parameterChangeMarksOutOfDate
  errorsNameTheFile
  saveAndOpenResult
  exportAnimation
  exportAnimationMatchesCli
  exportsKeepTheInputSurface
  exportGltfMatchesCli
  openReferenceToolAnimation
  openSceneAsksWhichMesh
  addSequenceFolder)

studio_gui_tests(test_jobs
  cancelKeepsPreviousResult
  statusLineFollowsTheRun)

studio_gui_tests(test_view
  viewShowsMeshAndChangesWithWeight
  logColoursShowSmallMagnitudes
  legendAndCaptionBesideTheMesh
  legendColumnKeepsTheMeshWhole
  captionChangesKeepTheMeshViewport
  playbackAdvancesFrames
  showWhatMovedColoursTheEditedPose
  materialGroupsColourTheView
  textureShowsOnTheMesh)

studio_gui_tests(test_editing
  dragHandleFollowsCursorAndUndoes
  localDragStaysWithinFalloffVertex
  localDragStaysWithinFalloffDeformationGradient
  viewShortcutsKeepTheDragTool
  dragFalloffPersistsAndZeroIsWeightsOnly
  clearLocalEditsIsUndoable
  sliderDragIsOneUndoStep)

studio_gui_tests(test_handles
  pinnedHandleHoldsWhileAnotherIsDragged
  shiftClickPinHoldsWhileAnotherIsDragged
  secondDragKeepsTheFirstHandleAtItsTarget
  secondDragKeepsTheFirstTargetWeightsOnly
  autoReachComesFromTheData
  fitToMarkersLandsTheHandles
  clickPinsWithoutPreparingADrag)

studio_gui_tests(test_session
  sessionKeepsLocalEdits
  sessionRestoredAfterKill
  sessionKeepsHandlesAndUnsavedPoses)

studio_gui_tests(test_scripted
  sliderUpdateRateExample
  sliderUpdateRateIctFacehead)
