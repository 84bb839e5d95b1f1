# Plant and sensor models (nf::sim).
