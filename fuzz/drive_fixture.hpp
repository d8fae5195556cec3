// Small dataset folders the fuzz targets of whole-folder readers write one file into per input:
// a KITTI odometry sequence (calib_kitti) and a KITTI raw drive (calib_kitti_raw, oxts), each
// with two 32x16 stereo pairs and valid text files.
#pragma once

#include <string>

#include "fuzz_support.hpp"

namespace furrow::fuzz {

/// The KITTI raw calib_cam_to_cam.txt of the drive below (32x16 raw images, S_rect 30x14).
extern const char kKittiRawCalib[];

/// A KITTI odometry sequence in `folder`: image_0/, image_1/ (000000.png, 000001.png), times.txt.
/// calib.txt is the target's to write.
void WriteKittiSequence(const TempFolder& folder);

/// A KITTI raw drive in `folder`: image_00/, image_01/ (data/ with two frames, timestamps.txt),
/// calib_cam_to_cam.txt, calib_imu_to_velo.txt, calib_velo_to_cam.txt and oxts/ (two records,
/// timestamps.txt).
void WriteKittiRawDrive(const TempFolder& folder);

/// The two OXTS records and the oxts/timestamps.txt WriteKittiRawDrive writes.
extern const char kOxtsRecord0[], kOxtsRecord1[], kOxtsStamps[];

}  // namespace furrow::fuzz
