flight_add_areas()  # every area below (top-level CMakeLists.txt)
