set(GP_CONSUMER_FLAGS "")
if(GP_SANITIZE)
  set(GP_CONSUMER_FLAGS "-fsanitize=address,undefined")
endif()
add_test(NAME install.find_package_and_pkgconfig
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} "${GP_CONSUMER_FLAGS}")
