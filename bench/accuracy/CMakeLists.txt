# Accuracy campaign of the north-finding core (writes docs/accuracy.md when redirected there).
add_executable(accuracy_campaign accuracy_campaign.cpp)
target_link_libraries(accuracy_campaign PRIVATE nf_northfinder_core nf::options)
