<PAMDataset>
  <PAMRasterBand band="1">
    <Metadata>
      <MDI key="STATISTICS_MAXIMUM">2062</MDI>
      <MDI key="STATISTICS_MEAN">1670.6350632069</MDI>
      <MDI key="STATISTICS_MINIMUM">1165</MDI>
      <MDI key="STATISTICS_STDDEV">193.1282350954</MDI>
      <MDI key="STATISTICS_VALID_PERCENT">78.02</MDI>
    </Metadata>
  </PAMRasterBand>
</PAMDataset>
