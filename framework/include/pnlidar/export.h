#pragma once

// The framework builds with hidden visibility; what plugins and tools may use is marked.
#define PNLIDAR_API __attribute__((visibility("default")))
