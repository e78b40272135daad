#include "vtkPointGIDepthComposite.h"

#include "vtkCommunicator.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>

vtkStandardNewMacro(vtkPointGIDepthComposite);

//------------------------------------------------------------------------------
vtkPointGIDepthComposite::~vtkPointGIDepthComposite()
{
  this->ReleaseGraphicsResources(nullptr);
}

//------------------------------------------------------------------------------
void vtkPointGIDepthComposite::ReleaseGraphicsResources(vtkWindow* w)
{
  this->Outputs.push_back(this->Depth);
  for (vtkTextureObject* t : this->Outputs)
  {
    if (t)
    {
      if (w)
      {
        t->ReleaseGraphicsResources(w);
      }
      t->Delete();
    }
  }
  this->Outputs.clear();
  this->Depth = nullptr;
  this->Local = std::vector<float>();
  this->Reduced = std::vector<float>();
  this->LocalDepth = std::vector<float>();
  this->ReducedDepth = std::vector<float>();
  this->Nearest = std::vector<char>();
}

//------------------------------------------------------------------------------
bool vtkPointGIDepthComposite::IsActive() const
{
  return this->Controller && this->Controller->GetNumberOfProcesses() > 1;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkPointGIDepthComposite::GetOutput(int k) const
{
  return (k >= 0 && static_cast<size_t>(k) < this->Outputs.size()) ? this->Outputs[static_cast<size_t>(k)]
                                                                  : nullptr;
}

//------------------------------------------------------------------------------
bool vtkPointGIDepthComposite::Composite(vtkOpenGLRenderWindow* context, vtkTextureObject* depth,
  const std::vector<vtkTextureObject*>& inputs, int w, int h)
{
  this->LastBytes = 0.0;
  if (!this->IsActive() || !depth || w <= 0 || h <= 0)
  {
    return false;
  }
  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
  const size_t k = inputs.size();
  const size_t stride = 4 * k + 1; // every input's rgba, then the count of nearest ranks
  this->LocalDepth.resize(n);
  this->ReducedDepth.resize(n);
  this->Local.assign(stride * n, 0.0f);
  this->Reduced.resize(stride * n);
  this->Nearest.assign(n, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  depth->Bind();
  glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, this->LocalDepth.data());
  if (!this->Controller->AllReduce(this->LocalDepth.data(), this->ReducedDepth.data(),
        static_cast<vtkIdType>(n), vtkCommunicator::MIN_OP))
  {
    glBindTexture(GL_TEXTURE_2D, 0);
    return false;
  }
  for (size_t i = 0; i < n; ++i)
  {
    this->Nearest[i] = this->LocalDepth[i] < 1.0f && this->LocalDepth[i] <= this->ReducedDepth[i];
  }
  std::vector<float> texels(4 * n);
  for (size_t t = 0; t < k; ++t)
  {
    if (!inputs[t])
    {
      continue;
    }
    inputs[t]->Bind();
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, texels.data());
    for (size_t i = 0; i < n; ++i)
    {
      if (this->Nearest[i])
      {
        std::copy_n(&texels[4 * i], 4, &this->Local[stride * i + 4 * t]);
      }
    }
  }
  glBindTexture(GL_TEXTURE_2D, 0);
  for (size_t i = 0; i < n; ++i)
  {
    this->Local[stride * i + 4 * k] = this->Nearest[i] ? 1.0f : 0.0f;
  }
  if (!this->Controller->AllReduce(this->Local.data(), this->Reduced.data(),
        static_cast<vtkIdType>(stride * n), vtkCommunicator::SUM_OP))
  {
    return false;
  }
  this->LastBytes = 4.0 * static_cast<double>(n) * static_cast<double>(stride + 1);

  auto upload = [&](vtkTextureObject*& t, int comps, const float* data) {
    if (!t)
    {
      t = vtkTextureObject::New();
      t->SetContext(context);
      t->SetMinificationFilter(vtkTextureObject::Nearest);
      t->SetMagnificationFilter(vtkTextureObject::Nearest);
      t->SetWrapS(vtkTextureObject::ClampToEdge);
      t->SetWrapT(vtkTextureObject::ClampToEdge);
    }
    if (static_cast<int>(t->GetWidth()) == w && static_cast<int>(t->GetHeight()) == h &&
      t->GetComponents() == comps && t->GetHandle() != 0)
    {
      t->Bind();
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, h, comps == 4 ? GL_RGBA : GL_RED, GL_FLOAT, data);
      glBindTexture(GL_TEXTURE_2D, 0);
      return true;
    }
    return t->Create2DFromRaw(static_cast<unsigned int>(w), static_cast<unsigned int>(h), comps,
      VTK_FLOAT, const_cast<float*>(data));
  };
  if (this->Outputs.size() < k)
  {
    this->Outputs.resize(k, nullptr);
  }
  for (size_t t = 0; t < k; ++t)
  {
    for (size_t i = 0; i < n; ++i)
    {
      const float count = this->Reduced[stride * i + 4 * k];
      for (int c = 0; c < 4; ++c)
      {
        // Two ranks at exactly the same depth (a point on both): their mean.
        texels[4 * i + c] = this->Reduced[stride * i + 4 * t + c] / std::max(1.0f, count);
      }
    }
    if (!upload(this->Outputs[t], 4, texels.data()))
    {
      return false;
    }
  }
  return upload(this->Depth, 1, this->ReducedDepth.data());
}
