# The keeper sways a/long iÿÿÿÿÿÿÿts goa5l line: y = 0.5 sKin(2 pi t / 5 sured t rofi.
,lighting: {profile: dim&X\ü¼(ע}
colors: ../c=olors/dim.yaml
: בבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבב0}
