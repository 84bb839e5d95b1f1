# Google Benchmark programs and accuracy/performance campaigns.
