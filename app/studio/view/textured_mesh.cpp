#include "view/textured_mesh.h"

#include <algorithm>
#include <map>
#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellPicker.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTexture.h>

#include "view/colour_tables.h"

namespace studio {

void TexturedMesh::build(vtkRenderer* renderer, vtkCellPicker* picker, const sdg::Triangles& faces, const sdg::Texcoords& texcoords,
                         const sdg::Triangles& cornerTexcoords, const QList<QImage>& images, const Eigen::VectorXi& triangleImage) {
    clear();
    if (faces.rows() == 0 || cornerTexcoords.rows() != faces.rows() || triangleImage.size() != faces.rows() || images.isEmpty()) return;
    renderer_ = renderer;
    picker_ = picker;
    // One part per image that some triangle shows, one (index images.size()) for the others.
    const int plain = static_cast<int>(images.size());
    std::vector<std::vector<int>> trianglesOf(images.size() + 1);
    for (Eigen::Index t = 0; t < faces.rows(); ++t) {
        const int image = triangleImage[t];
        trianglesOf[static_cast<size_t>(image >= 0 && image < plain ? image : plain)].push_back(static_cast<int>(t));
    }
    for (int image = 0; image <= plain; ++image) {
        const std::vector<int>& triangles = trianglesOf[static_cast<size_t>(image)];
        if (triangles.empty()) continue;
        Part part;
        part.triangles = triangles;
        auto tcoords = vtkSmartPointer<vtkFloatArray>::New();
        tcoords->SetNumberOfComponents(2);
        tcoords->SetName("TCoords");
        std::map<std::pair<int, int>, vtkIdType> pointOf;  // (vertex, texcoord row) -> point
        auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
        auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
        connectivity->SetNumberOfValues(static_cast<vtkIdType>(3 * triangles.size()));
        offsets->SetNumberOfValues(static_cast<vtkIdType>(triangles.size() + 1));
        for (size_t i = 0; i < triangles.size(); ++i) {
            offsets->SetValue(static_cast<vtkIdType>(i), static_cast<vtkIdType>(3 * i));
            for (int c = 0; c < 3; ++c) {
                const int v = faces(triangles[i], c);
                const int uv = cornerTexcoords(triangles[i], c);
                const auto [it, added] = pointOf.emplace(std::make_pair(v, uv), static_cast<vtkIdType>(part.vertexOf.size()));
                if (added) {
                    part.vertexOf.push_back(v);
                    const bool has = uv >= 0 && uv < texcoords.rows();
                    const float st[2] = {has ? static_cast<float>(texcoords(uv, 0)) : 0.0f, has ? static_cast<float>(texcoords(uv, 1)) : 0.0f};
                    tcoords->InsertNextTypedTuple(st);
                }
                connectivity->SetValue(static_cast<vtkIdType>(3 * i + static_cast<size_t>(c)), it->second);
            }
        }
        offsets->SetValue(static_cast<vtkIdType>(triangles.size()), static_cast<vtkIdType>(3 * triangles.size()));
        auto cells = vtkSmartPointer<vtkCellArray>::New();
        cells->SetData(offsets, connectivity);
        auto points = vtkSmartPointer<vtkPoints>::New();
        points->SetDataTypeToFloat();
        points->SetNumberOfPoints(static_cast<vtkIdType>(part.vertexOf.size()));
        auto normals = vtkSmartPointer<vtkFloatArray>::New();
        normals->SetNumberOfComponents(3);
        normals->SetNumberOfTuples(static_cast<vtkIdType>(part.vertexOf.size()));
        part.polyData = vtkSmartPointer<vtkPolyData>::New();
        part.polyData->SetPoints(points);
        part.polyData->SetPolys(cells);
        part.polyData->GetPointData()->SetNormals(normals);
        part.polyData->GetPointData()->SetTCoords(tcoords);
        auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
        mapper->SetInputData(part.polyData);
        mapper->ScalarVisibilityOff();
        part.actor = vtkSmartPointer<vtkActor>::New();
        part.actor->SetMapper(mapper);
        part.actor->GetProperty()->SetSpecular(0.15);
        part.actor->GetProperty()->SetSpecularPower(20.0);
        if (image < plain) {
            // Prepared by the caller (RGBA8888, bottom row first); another format is converted here.
            const QImage& given = images[image];
            const QImage rgba = given.format() == QImage::Format_RGBA8888 ? given : given.convertToFormat(QImage::Format_RGBA8888);
            auto data = vtkSmartPointer<vtkImageData>::New();
            data->SetDimensions(rgba.width(), rgba.height(), 1);
            data->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
            auto* pixels = static_cast<unsigned char*>(data->GetScalarPointer());
            for (int y = 0; y < rgba.height(); ++y)
                std::copy_n(rgba.constScanLine(y), 4 * static_cast<size_t>(rgba.width()), pixels + 4 * static_cast<size_t>(y) * static_cast<size_t>(rgba.width()));
            auto texture = vtkSmartPointer<vtkTexture>::New();
            texture->SetInputData(data);
            texture->InterpolateOn();
            texture->RepeatOn();  // OBJ's texture coordinates wrap outside 0..1
            part.actor->SetTexture(texture);
            part.actor->GetProperty()->SetColor(1.0, 1.0, 1.0);  // the image's own colours, lit
        } else {
            part.actor->GetProperty()->SetColor(kMeshGrey, kMeshGrey, kMeshGrey);
        }
        part.actor->SetVisibility(false);
        renderer->AddActor(part.actor);
        picker->AddPickList(part.actor);
        parts_.push_back(std::move(part));
    }
}

void TexturedMesh::clear() {
    for (const Part& part : parts_) {
        renderer_->RemoveActor(part.actor);
        picker_->DeletePickList(part.actor);
    }
    parts_.clear();
}

void TexturedMesh::setVisible(bool on) {
    for (const Part& part : parts_) part.actor->SetVisibility(on);
}

bool TexturedMesh::visible() const { return !parts_.empty() && parts_.front().actor->GetVisibility(); }

void TexturedMesh::follow(const float* p, const float* n) {
    for (const Part& part : parts_) {
        vtkPoints* points = part.polyData->GetPoints();
        float* q = static_cast<vtkFloatArray*>(points->GetData())->GetPointer(0);
        float* m = static_cast<vtkFloatArray*>(part.polyData->GetPointData()->GetNormals())->GetPointer(0);
        for (size_t i = 0; i < part.vertexOf.size(); ++i) {
            const size_t v = static_cast<size_t>(part.vertexOf[i]);
            std::copy_n(p + 3 * v, 3, q + 3 * i);
            std::copy_n(n + 3 * v, 3, m + 3 * i);  // smooth across the texture's seams, as the plain mesh
        }
        points->GetData()->Modified();
        points->Modified();
        part.polyData->GetPointData()->GetNormals()->Modified();
    }
}

bool TexturedMesh::triangleOf(const vtkProp* actor, vtkIdType cell, vtkIdType* triangle) const {
    for (const Part& part : parts_)
        if (actor == part.actor.Get()) {
            *triangle = cell >= 0 && cell < static_cast<vtkIdType>(part.triangles.size()) ? part.triangles[static_cast<size_t>(cell)] : -1;
            return true;
        }
    return false;
}

}  // namespace studio
