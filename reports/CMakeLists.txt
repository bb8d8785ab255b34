# reports/: the certification evidence (reports/evidence.py, run by `sams evidence`) and the
# tools it runs that are not tests: the NUM-1/NUM-2 survey.
find_package(nlohmann_json REQUIRED)
add_executable(sams_num_survey tools/num_survey.cpp)
target_link_libraries(sams_num_survey PRIVATE sams_reference nlohmann_json::nlohmann_json)
