add_library(spotkick_behavior INTERFACE)
add_library(spotkick::behavior ALIAS spotkick_behavior)
