# Real HAL back ends, one folder per board (see README.md). Each is a library that a board's
# main() links; they build wherever their OS is the target, so the Linux one is built (and
# tested) both on the host and in the aarch64 cross build.
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  add_library(cpt_board_linux_can STATIC
    linux_can/file_parameter_store.cpp
  )
  add_library(cpt::board_linux_can ALIAS cpt_board_linux_can)
  target_link_libraries(cpt_board_linux_can PUBLIC cpt::hal)
  target_include_directories(cpt_board_linux_can PUBLIC ${PROJECT_SOURCE_DIR})
  cpt_firmware_rules(cpt_board_linux_can)
endif()
