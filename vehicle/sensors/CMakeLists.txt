# The Pi's own sensors: datasheet compensation (pure), the drivers over the I2cDevice seam and
# the Linux i2c-dev bus.
target_sources(scorpion_vehicle PRIVATE Ms5837Compensation.cpp Bmp388Compensation.cpp
                                        SensorError.cpp Ms5837.cpp Bmp388.cpp LeakDebouncer.cpp
                                        LinuxI2cDevice.cpp SensorProbe.cpp)
