#include "vtkAnalyticMetricFilter.h"

#include "AnalyticMetric.h"

#include <vtkDoubleArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPointSet.h>
#include <vtkSMPTools.h>

#include <cmath>

vtkStandardNewMacro(vtkAnalyticMetricFilter);

vtkAnalyticMetricFilter::vtkAnalyticMetricFilter()
{
  this->SetMetricName("cube-linear");
  this->SetResultArrayName("metric");
}

vtkAnalyticMetricFilter::~vtkAnalyticMetricFilter()
{
  this->SetMetricName(nullptr);
  this->SetResultArrayName(nullptr);
}

int vtkAnalyticMetricFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0]);
  vtkPointSet* output = vtkPointSet::GetData(outputVector);
  output->ShallowCopy(input);

  paraadapt::AnalyticMetricKind kind;
  if (!this->MetricName || !paraadapt::ParseAnalyticMetricName(this->MetricName, kind))
  {
    vtkErrorMacro("unknown metric name '" << (this->MetricName ? this->MetricName : "")
                                          << "': expected cube-linear, polar-1, polar-2 or uniform");
    output->Initialize();
    return 0;
  }
  if (!(this->Complexity >= 0.0) || !std::isfinite(this->Complexity))
  {
    vtkErrorMacro("Complexity must be 0 (the metric as defined) or a positive number (got "
      << this->Complexity << ")");
    output->Initialize();
    return 0;
  }
  const double scale = paraadapt::ComplexityScaleFactor(kind, this->Complexity);
  const vtkIdType n = input->GetNumberOfPoints();
  vtkNew<vtkDoubleArray> metric;
  metric->SetName(this->ResultArrayName ? this->ResultArrayName : "metric");
  metric->SetNumberOfComponents(6);
  metric->SetNumberOfTuples(n);
  double* out = metric->GetPointer(0);
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    double x[3];
    for (vtkIdType p = begin; p < end; ++p)
    {
      input->GetPoint(p, x);
      const paraadapt::SymTensor m = paraadapt::EvaluateAnalyticMetric(kind, x);
      for (int k = 0; k < 6; ++k)
      {
        out[6 * p + k] = scale * m[k];
      }
    }
  });
  // Active tensors: ParaView's array pickers and Tensor Glyph default to it.
  output->GetPointData()->SetTensors(metric);
  return 1;
}

void vtkAnalyticMetricFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MetricName: " << (this->MetricName ? this->MetricName : "(none)") << "\n";
  os << indent << "Complexity: " << this->Complexity << "\n";
  os << indent << "ResultArrayName: " << (this->ResultArrayName ? this->ResultArrayName : "(none)")
     << "\n";
}
