# The Katana arm of §3.7: KNI's kinematics of the 6M180, the collision
# filter, the base model with recording and reaching movements, and the
# simulated arm.
add_library(fgc_katana SHARED
  KatanaBaseModel.cpp
  KatanaKinematics.cpp
  SimulatedKatana.cpp
)
target_include_directories(fgc_katana PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fgc_katana PUBLIC fgc_datasources PRIVATE fgc_error)
