add_library(spotkick_robot INTERFACE)
add_library(spotkick::robot ALIAS spotkick_robot)
