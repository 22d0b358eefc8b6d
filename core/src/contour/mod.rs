//! Contours from images: decode, threshold, trace (marching squares), resample (issue #6).
