# The manipulators' Linux hardware: BTS7960 H-bridges on sysfs PWM, libgpiod enables and IIO
# current sense.
pkg_check_modules(GPIOD REQUIRED IMPORTED_TARGET libgpiod>=1.6)
target_sources(scorpion_vehicle PRIVATE SysfsFile.cpp SysfsPwm.cpp IioAnalogInput.cpp
                                        GpiodOutput.cpp Bts7960.cpp)
target_link_libraries(scorpion_vehicle PUBLIC PkgConfig::GPIOD)
