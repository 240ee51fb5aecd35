add_library(spotkick_app INTERFACE)
add_library(spotkick::app ALIAS spotkick_app)
