#pragma once
// The mesh with its texture images (the input's map_Kd) for VtkViewWidget: one VTK actor per
// image (and one, grey, for the triangles without), each with a point per distinct (vertex,
// texcoord) corner, whose positions and normals follow the plain mesh's. The widget shows it
// instead of the plain mesh when no colouring is shown.
#include <Eigen/Core>
#include <QImage>
#include <QList>
#include <vector>
#include <vtkSmartPointer.h>
#include <vtkType.h>

#include "sparsedg/core/mesh.h"

class vtkActor;
class vtkCellPicker;
class vtkPolyData;
class vtkProp;
class vtkRenderer;

namespace studio {

class TexturedMesh {
public:
    // Destroyed with its widget, after or before the renderer and picker: it leaves them as they are.
    TexturedMesh() = default;
    TexturedMesh(const TexturedMesh&) = delete;
    TexturedMesh& operator=(const TexturedMesh&) = delete;

    // Triangle t of `faces` shows images[triangleImage[t]] through its corners' rows of
    // `texcoords` (OBJ's (u, v), v up), -1: grey. The images are as VTK's textures take them:
    // bottom row first (as OBJ's v), RGBA8888 (SceneController converts them off the GUI thread). The parts are added to `renderer` (hidden) and
    // to `picker`'s list; nothing is built when the tables do not fit the faces.
    void build(vtkRenderer* renderer, vtkCellPicker* picker, const sdg::Triangles& faces, const sdg::Texcoords& texcoords,
               const sdg::Triangles& cornerTexcoords, const QList<QImage>& images, const Eigen::VectorXi& triangleImage);
    void clear();  // removes the parts from the renderer and the picker
    bool empty() const { return parts_.empty(); }
    void setVisible(bool on);
    bool visible() const;
    // Copies the mesh's points and normals (3 floats per vertex each) to the parts' corners.
    void follow(const float* points, const float* normals);
    // When `actor` is a part: `*triangle` = the triangle of its cell `cell` (-1: none), true.
    bool triangleOf(const vtkProp* actor, vtkIdType cell, vtkIdType* triangle) const;

private:
    struct Part {
        vtkSmartPointer<vtkPolyData> polyData;
        vtkSmartPointer<vtkActor> actor;
        std::vector<int> vertexOf;   // per point of the part, its mesh vertex
        std::vector<int> triangles;  // per cell of the part, its triangle
    };
    std::vector<Part> parts_;
    vtkRenderer* renderer_ = nullptr;
    vtkCellPicker* picker_ = nullptr;
};

}  // namespace studio
