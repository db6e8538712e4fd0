      <PropertyGroup label="Feature Points">
        <Property name="FeatureNeighborhoodFraction" />
        <Property name="MinimumProminence" />
        <Property name="FineFeatures" />
        <Property name="MirrorMethod" />
      </PropertyGroup>
      <PropertyGroup label="Boundary Refinement">
        <Property name="RefineBoundaries" />
        <Property name="RefinementBandWidth" />
      </PropertyGroup>
