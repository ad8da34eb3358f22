scorpion_add_unit_test(media CameraSetTest.cpp FrameBranchTest.cpp FrameStampTest.cpp GstChainTest.cpp
                       H264EncoderTest.cpp KeyframeLimiterTest.cpp MjpegBranchTest.cpp
                       RtcpFeedbackTest.cpp RtcpLinkTest.cpp TeeBranchTest.cpp)
