#include "ui/render/PngFile.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <cstring>
#include <stdexcept>
#include <system_error>

namespace ghostlab::ui {

void writePng(const std::filesystem::path& file, const RgbaImage& image) {
  if (image.empty()) throw std::runtime_error(file.string() + ": no image to write");
  const auto dir = file.parent_path();
  if (!dir.empty() && !std::filesystem::is_directory(dir))
    throw std::runtime_error(file.string() + ": the folder " + dir.string() + " does not exist");
  vtkNew<vtkImageData> data;
  data->SetDimensions(image.width, image.height, 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  auto* dst = static_cast<unsigned char*>(data->GetScalarPointer());
  const std::size_t row = std::size_t(image.width) * 4;
  for (int y = 0; y < image.height; ++y)  // VTK images start at the bottom row
    std::memcpy(dst + std::size_t(image.height - 1 - y) * row, image.pixels.data() + std::size_t(y) * row, row);
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(file.c_str());
  writer->SetInputData(data);
  writer->Write();
  std::error_code ec;
  if (writer->GetErrorCode() != 0 || std::filesystem::file_size(file, ec) == 0 || ec)
    throw std::runtime_error(file.string() + ": cannot write the PNG");
}

RgbaImage readPng(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) throw std::runtime_error(file.string() + ": no such image");
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(file.c_str())) throw std::runtime_error(file.string() + ": not a PNG file");
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkImageData* data = reader->GetOutput();
  int dims[3] = {0, 0, 0};
  data->GetDimensions(dims);
  const int comps = data->GetNumberOfScalarComponents();
  if (dims[0] <= 0 || dims[1] <= 0 || data->GetScalarType() != VTK_UNSIGNED_CHAR || comps < 1 || comps > 4)
    throw std::runtime_error(file.string() + ": unsupported PNG (8-bit grey, RGB or RGBA expected)");
  RgbaImage img;
  img.width = dims[0];
  img.height = dims[1];
  img.pixels.resize(std::size_t(img.width) * img.height * 4);
  const auto* src = static_cast<const unsigned char*>(data->GetScalarPointer());
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const unsigned char* s = src + (std::size_t(img.height - 1 - y) * img.width + x) * comps;
      std::uint8_t* d = img.at(x, y);
      if (comps <= 2) {
        d[0] = d[1] = d[2] = s[0];
        d[3] = comps == 2 ? s[1] : 255;
      } else {
        d[0] = s[0];
        d[1] = s[1];
        d[2] = s[2];
        d[3] = comps == 4 ? s[3] : 255;
      }
    }
  return img;
}

}  // namespace ghostlab::ui
