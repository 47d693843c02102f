# Small programs a user copies from. scripts/demo runs them on their built-in defaults.
add_executable(rota_tour tour.cpp)
target_link_libraries(rota_tour PRIVATE rota::rota rota_warnings)

if(ROTA_BUILD_TESTS)
  add_test(NAME example.tour COMMAND rota_tour)
endif()

if(ROTA_WITH_OPENMESH)
  add_subdirectory(deform)
endif()
