#Simulated chips on the I2cDevice seam : the sensor drivers run against them unchanged.
target_sources(scorpion_vehicle PRIVATE Ms5837Emulator.cpp Bmp388Emulator.cpp)
