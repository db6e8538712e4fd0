      <IntVectorProperty name="NumberOfLandmarks"
                         command="SetNumberOfLandmarks"
                         number_of_elements="1"
                         default_values="@NumberOfLandmarks@">
        <IntRangeDomain name="range"
                        min="@NumberOfLandmarksMinValue@"
                        max="@NumberOfLandmarksMaxValue@" />
        <Documentation>
          MDS embedding: vertices whose geodesic distance rows drive the embedding and give the
          geodesic sums of the feature points, chosen by farthest-point sampling (default
          @NumberOfLandmarks@; 128 for very large meshes). Prominent Segmentation embeds only a
          plain-mesh input; for an MDS Embedding input without LandmarkIds, this is the number of
          farthest-point landmarks of the geodesic sums.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfStressIterations"
                         command="SetNumberOfStressIterations"
                         number_of_elements="1"
                         default_values="@NumberOfStressIterations@">
        <IntRangeDomain name="range"
                        min="@NumberOfStressIterationsMinValue@"
                        max="@NumberOfStressIterationsMaxValue@" />
        <Documentation>
          MDS embedding: stress-majorization iterations after the initial landmark embedding
          (default @NumberOfStressIterations@; the paper uses 30 to 50); 0 keeps the initial
          embedding. Unused by Prominent Segmentation for an MDS Embedding input.
        </Documentation>
      </IntVectorProperty>
