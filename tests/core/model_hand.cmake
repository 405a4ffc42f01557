# Tests of the hand model and profile.
dexplan_add_test(tst_hand_profile SOURCES ${CMAKE_CURRENT_LIST_DIR}/model_hand/tst_hand_profile.cpp LIBS dexplan_core LABELS core)
dexplan_add_test(tst_hand_model SOURCES ${CMAKE_CURRENT_LIST_DIR}/model_hand/tst_hand_model.cpp LIBS dexplan_core LABELS core)
dexplan_add_test(tst_real_hands SOURCES ${CMAKE_CURRENT_LIST_DIR}/model_hand/tst_real_hands.cpp LIBS dexplan_core LABELS core)
