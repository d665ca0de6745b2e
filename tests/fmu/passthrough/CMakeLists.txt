# The test FMUs of the estimator slot (fmu/include/footfall/fmu/slot_estimator.hpp): a
# schedule pass-through contact estimator as an FMI 3.0 and an FMI 2.0 co-simulation FMU,
# each a shared library built from the standard's C API (footfall's own declarations of it,
# fmu/include/footfall/fmu/footfall_fmi{2,3}.h) plus a hand-written modelDescription.xml,
# zipped the way fmu/ packages footfall's FMUs, with the binary in the standard's platform
# folder (FMI 2: binaries/linux64, FMI 3: binaries/x86_64-linux):
#   ${CMAKE_BINARY_DIR}/tests/passthrough_contact_fmi3.fmu, .../passthrough_contact_fmi2.fmu
# (both with the FMU state: canGetAndSetFMUState, canSerializeFMUState), and the FMI 3 one
# without the six FMU-state functions (passthrough_contact_fmi3_nostate.fmu:
# the standard requires them, but exporters leave them out when canGetAndSetFMUState is false,
# and the importer must still load such an FMU).
set(FOOTFALL_TEST_FMUS "")
set(FOOTFALL_TEST_FMU_STATES TRUE)  # the pass-through saves its state (FMI get / set / serialize)


footfall_test_fmu(passthrough passthrough_contact_fmi3 3)
footfall_test_fmu(passthrough passthrough_contact_fmi2 2)
footfall_test_fmu(passthrough passthrough_contact_fmi3_nostate 3 FOOTFALL_TEST_FMU_WITHOUT_STATE_FUNCTIONS)
set(FOOTFALL_PASSTHROUGH_FMU3_PATH ${CMAKE_BINARY_DIR}/tests/passthrough_contact_fmi3.fmu
    CACHE INTERNAL "test FMU")
set(FOOTFALL_PASSTHROUGH_FMU2_PATH ${CMAKE_BINARY_DIR}/tests/passthrough_contact_fmi2.fmu
    CACHE INTERNAL "test FMU")
set(FOOTFALL_PASSTHROUGH_FMU3_NOSTATE_PATH
    ${CMAKE_BINARY_DIR}/tests/passthrough_contact_fmi3_nostate.fmu CACHE INTERNAL "test FMU")
add_custom_target(footfall_test_fmus ALL DEPENDS ${FOOTFALL_TEST_FMUS})
